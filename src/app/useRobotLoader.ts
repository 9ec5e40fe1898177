// Loads whatever robot the current program names into robotStore, again whenever it changes.
import { useEffect } from 'react';
import { useProgramStore } from '../store/programStore';
import { applyRobot } from '../store/applyRobot';
import { inspectUrdf } from '../worker/urdfInspector';
import { fetchBytes, robotKey } from '../robots/loadRobot';

export function useRobotLoader() {
  const robot = useProgramStore((s) => s.program.robot);
  const key = robotKey(robot);
  useEffect(() => {
    void applyRobot(robot, { fetchBytes, inspect: inspectUrdf });
    // eslint-disable-next-line react-hooks/exhaustive-deps -- the key says when the robot changed
  }, [key]);
}
