// The real robot, from the link's feedback topic, drawn as a translucent ghost over the commanded
// one: where they differ, the robot lags or misses the command. Only while joint states arrive.
import { useFrame } from '@react-three/fiber';
import { useEffect, useRef } from 'react';
import { useStore } from 'zustand';
import * as THREE from 'three';
import { buildRobot, type BuiltRobot } from './buildRobot';
import { useRobotStore } from '../store/robotStore';
import { feedbackStore, useLinkStore } from '../link/linkStore';

const ghostMaterial = new THREE.MeshStandardMaterial({ color: 0x7dd3fc, transparent: true, opacity: 0.35, depthWrite: false, roughness: 0.6 });

/** Every mesh of the ghost in the ghost's material (meshes load late: applied again as they come). */
function ghostify(root: THREE.Object3D) {
  root.traverse((o) => {
    const mesh = o as THREE.Mesh;
    if (mesh.isMesh && mesh.material !== ghostMaterial) {
      mesh.material = ghostMaterial;
      mesh.renderOrder = 1;
    }
  });
}

export function GhostRobot() {
  const connected = useLinkStore((s) => s.status.phase === 'connected');
  const hasFeedback = useStore(feedbackStore, (s) => s.frame > 0);
  const urdf = useRobotStore((s) => s.urdf);
  const resolveMesh = useRobotStore((s) => s.resolveMesh);
  const visuals = useRobotStore((s) => s.visuals);
  const linkShapes = useRobotStore((s) => s.linkShapes);
  const show = connected && hasFeedback && !!urdf && !!resolveMesh;
  // Built into a group imperatively (no React state): the build is an external object with its own lifetime.
  const group = useRef<THREE.Group>(null);
  const built = useRef<BuiltRobot | null>(null);
  const shown = useRef(-1);
  useEffect(() => {
    if (!show || !urdf || !resolveMesh || !group.current) return;
    let robot: BuiltRobot | null = null;
    try {
      robot = buildRobot(urdf, resolveMesh, () => robot && ghostify(robot.robot), visuals === 'primitives' ? { primitiveVisuals: linkShapes } : {});
    } catch {
      return; // the main view reports a URDF it cannot draw
    }
    ghostify(robot.robot);
    group.current.add(robot.robot);
    built.current = robot;
    shown.current = -1;
    return () => {
      built.current = null;
      robot.dispose();
    };
  }, [show, urdf, resolveMesh, visuals, linkShapes]);

  useFrame(() => {
    const robot = built.current;
    if (!robot) return;
    const fb = feedbackStore.getState();
    if (fb.frame === shown.current) return;
    shown.current = fb.frame;
    for (const [name, value] of fb.positions) if (robot.robot.joints[name]) robot.robot.setJointValue(name, value);
  });

  return <group ref={group} name="robot-ghost" visible={show} />;
}
