// Frames a newly loaded robot and the scene around it: once its meshes are in, the camera backs off
// along its current direction until the bounding sphere of the robot and the environment objects
// (which keep their world coordinates across robot changes) fits the view, and orbits its centre.
import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import * as THREE from 'three';
import { useRobotStore } from '../store/robotStore';

type Controls = { target: THREE.Vector3; update: () => void };

export function FitCameraToRobot({ robot }: { robot: THREE.Object3D }) {
  const done = useRobotStore((s) => s.meshes.done);
  const camera = useThree((s) => s.camera) as THREE.PerspectiveCamera;
  const controls = useThree((s) => s.controls) as unknown as Controls | null;
  const scene = useThree((s) => s.scene);
  useEffect(() => {
    if (!done || !controls) return;
    robot.updateMatrixWorld(true);
    const box = new THREE.Box3().setFromObject(robot);
    // the obstacle meshes only (not a transform gizmo beside a selected one)
    const obstacles = scene.getObjectByName('environment')?.children.filter((o) => o.name.startsWith('environment:')) ?? [];
    if (!box.isEmpty()) for (const o of obstacles) box.union(new THREE.Box3().setFromObject(o));
    if (!box.isEmpty()) frameSphere(camera, controls, box.getBoundingSphere(new THREE.Sphere()));
  }, [done, robot, camera, controls, scene]);
  return null;
}

/** Moves the camera along its current direction until `sphere` fits the view; the controls orbit its centre. */
function frameSphere(camera: THREE.PerspectiveCamera, controls: Controls, sphere: THREE.Sphere) {
  const radius = Math.max(sphere.radius, 0.2);
  const direction = camera.position.clone().sub(controls.target).normalize();
  // The narrower of the vertical and horizontal fields of view decides (tall or wide panes).
  const halfV = THREE.MathUtils.degToRad(camera.fov / 2);
  const halfH = Math.atan(Math.tan(halfV) * camera.aspect);
  const distance = (radius / Math.sin(Math.min(halfV, halfH))) * 1.02;
  controls.target.copy(sphere.center);
  camera.position.copy(sphere.center).addScaledVector(direction, distance);
  camera.near = distance / 100;
  camera.far = distance * 20;
  camera.updateProjectionMatrix();
  controls.update();
}
