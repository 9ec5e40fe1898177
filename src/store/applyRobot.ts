// Loads a robot into robotStore. The newest request wins; a failure keeps the loaded robot and
// shows the error (with its line in the URDF when known).
import type { ProgramRobot } from '../program/types';
import { useRobotStore } from './robotStore';
import { loadRobot, RobotLoadError, type RobotLoadDeps } from '../robots/loadRobot';

let generation = 0;

/** Resolves to true when `source` is now the loaded robot, false when it failed or was superseded. */
export async function applyRobot(source: ProgramRobot, deps: Omit<RobotLoadDeps, 'userFiles'>): Promise<boolean> {
  const mine = ++generation;
  const store = useRobotStore.getState();
  store.setLoading(true);
  try {
    const loaded = await loadRobot(source, { ...deps, userFiles: store.userFiles });
    if (mine !== generation) return false;
    useRobotStore.getState().setLoaded(loaded);
    return true;
  } catch (e) {
    if (mine !== generation) return false;
    const s = useRobotStore.getState();
    const err = e instanceof RobotLoadError ? e : new RobotLoadError('invalidInput', e instanceof Error ? e.message : String(e));
    s.setError({ kind: err.kind, message: err.message }, err.position);
    s.setLoading(false);
    return false;
  }
}
