// Checks the program's obstacles against the loaded robot at its start pose, again after every
// robot change and (shortly after) every obstacle edit: the solver's own collision model, on a
// solver holding only the robot, its collision shapes and the obstacles, so it works even when
// the program itself is refused (e.g. the Kiosk on a UR5, whose links it does not have).
import { useEffect } from 'react';
import { obstacleHits, startPoseConfig } from '../program/obstacles';
import { useObstacleStore } from '../store/obstacleStore';
import { useProgramStore } from '../store/programStore';
import { useRobotStore } from '../store/robotStore';
import { solverLinkShapes } from '../robots/collision/solverShapes';
import { startPoseProximity } from '../worker/urdfInspector';

const EDIT_SETTLE_MS = 300;

export function useObstacleCheck() {
  const environment = useProgramStore((s) => s.program.environment);
  const wanted = useProgramStore((s) => ('preset' in s.program.robot ? s.program.robot.preset : ''));
  const presetId = useRobotStore((s) => s.presetId);
  const urdf = useRobotStore((s) => s.urdf);
  const linkShapes = useRobotStore((s) => s.linkShapes);
  const loading = useRobotStore((s) => s.loading);
  useEffect(() => {
    if (!urdf || loading || presetId !== wanted) return; // the program's robot is still loading
    if (!environment.some((s) => s.frame === 'world')) return void useObstacleStore.setState({ hits: [] });
    let current = true;
    const timer = setTimeout(() => {
      startPoseProximity(startPoseConfig(urdf, solverLinkShapes(linkShapes), environment)).then(
        (proximity) => current && proximity && useObstacleStore.setState({ hits: obstacleHits(environment, proximity) }),
        () => current && useObstacleStore.setState({ hits: [] }), // a robot the solver refuses is reported where it is loaded
      );
    }, EDIT_SETTLE_MS);
    return () => {
      current = false;
      clearTimeout(timer);
    };
  }, [environment, urdf, linkShapes, loading, presetId, wanted]);
}
