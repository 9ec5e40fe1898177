// The robot in the scene: built from the loaded URDF, posed every frame from the live store.
import { useFrame } from '@react-three/fiber';
import { useEffect, useMemo, useRef } from 'react';
import { findPreset, resolvePresetUri } from '../robots/catalog';
import { liveStore } from '../store/liveStore';
import { useRobotStore } from '../store/robotStore';
import { buildRobot } from './buildRobot';

export function RobotView() {
  const urdf = useRobotStore((s) => s.urdf);
  const presetId = useRobotStore((s) => s.presetId);
  const setMeshes = useRobotStore((s) => s.setMeshes);
  const built = useMemo(() => {
    if (!urdf) return null;
    const preset = findPreset(presetId);
    try {
      return buildRobot(urdf, (uri) => (preset ? resolvePresetUri(preset, uri) : uri), setMeshes);
    } catch (e) {
      console.warn('the viewer could not parse the URDF', e);
      return null;
    }
  }, [urdf, presetId, setMeshes]);
  useEffect(() => () => built?.dispose(), [built]);

  const shownFrame = useRef(-1);
  useFrame(() => {
    if (!built) return;
    const live = liveStore.getState();
    if (live.frame === shownFrame.current) return;
    shownFrame.current = live.frame;
    live.jointNames.forEach((name, i) => built.robot.setJointValue(name, live.jointValues[i]));
  });

  return built ? <primitive object={built.robot} /> : null;
}
