// The robot in the scene: built from the loaded URDF, posed every frame from the live store.
import { useFrame } from '@react-three/fiber';
import { useEffect, useRef, useState } from 'react';
import { liveStore } from '../store/liveStore';
import { useRobotStore } from '../store/robotStore';
import { buildRobot, type BuiltRobot } from './buildRobot';
import { CollisionModel } from './CollisionModel';
import { FitCameraToRobot } from './FitCameraToRobot';

export function RobotView() {
  const urdf = useRobotStore((s) => s.urdf);
  const resolveMesh = useRobotStore((s) => s.resolveMesh);
  const visuals = useRobotStore((s) => s.visuals);
  const linkShapes = useRobotStore((s) => s.linkShapes);
  const showCollision = useRobotStore((s) => s.showCollision);
  const setMeshes = useRobotStore((s) => s.setMeshes);
  // Built in an effect, not during render: building reports mesh progress to the robot store at once,
  // and the three.js objects it makes must be disposed. The effect owns the robot and hands it over.
  const [built, setBuilt] = useState<BuiltRobot | null>(null);
  useEffect(() => {
    let robot: BuiltRobot | null = null;
    let current = true; // a disposed build's late mesh loads no longer report
    try {
      if (urdf && resolveMesh) {
        robot = buildRobot(urdf, resolveMesh, (r) => current && setMeshes(r), visuals === 'primitives' ? { primitiveVisuals: linkShapes } : {});
      }
    } catch (e) {
      console.warn('the viewer could not parse the URDF', e);
    }
    // eslint-disable-next-line react-hooks/set-state-in-effect -- the robot is made outside React, here
    setBuilt(robot);
    return () => {
      current = false;
      robot?.dispose();
    };
  }, [urdf, resolveMesh, visuals, linkShapes, setMeshes]);

  const shownFrame = useRef(-1);
  useFrame(() => {
    if (!built) return;
    const live = liveStore.getState();
    if (live.frame === shownFrame.current) return;
    shownFrame.current = live.frame;
    live.jointNames.forEach((name, i) => built.robot.setJointValue(name, live.jointValues[i]));
  });

  if (!built) return null;
  return (
    <>
      <primitive object={built.robot} />
      {showCollision && <CollisionModel robot={built.robot} />}
      <FitCameraToRobot robot={built.robot} />
    </>
  );
}
