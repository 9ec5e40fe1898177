// Loads whatever robot the current program names into robotStore, again whenever it changes.
import { useEffect } from 'react';
import { useProgramStore } from '../store/programStore';
import { applyRobot } from '../store/applyRobot';
import { inspectUrdf } from '../worker/urdfInspector';
import { fetchBytes, robotKey } from '../robots/loadRobot';

export function useRobotLoader() {
  // the key says when the robot changed (an edit elsewhere in the program makes a new object)
  const key = useProgramStore((s) => robotKey(s.program.robot));
  useEffect(() => {
    void applyRobot(useProgramStore.getState().program.robot, { fetchBytes, inspect: inspectUrdf });
  }, [key]);
}
