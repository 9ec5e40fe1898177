// Which obstacles intersect the robot, checked on the solver's proximity report of one frame: the
// first frame of a newly loaded robot and of each run (the robot at its start pose), and the first
// frame after the obstacles change (the robot where it is). Shown in the Problems panel.
import { create } from 'zustand';
import { obstacleHits, type ObstacleHit } from '../program/obstacles';
import type { ShapeSpec, SolverState } from '../solver/types';

type Check = 'start' | 'now';

type ObstacleStore = {
  hits: ObstacleHit[];
  /** The hits were found with the robot at its start pose. */
  atStart: boolean;
  /** What the next solved frame is checked as (null: not checked). */
  pending: Check | null;
};

export const useObstacleStore = create<ObstacleStore>()(() => ({ hits: [], atStart: false, pending: null }));

/** The next solved frame is checked (a 'start' request is not downgraded by a later 'now'). */
export function requestObstacleCheck(check: Check) {
  const { pending } = useObstacleStore.getState();
  useObstacleStore.setState({ pending: pending === 'start' ? 'start' : check });
}

/** Checks `state` if a check is pending. */
export function checkObstacles(state: SolverState, environment: ShapeSpec[]) {
  const { pending, hits } = useObstacleStore.getState();
  if (!pending) return;
  const next = obstacleHits(environment, state.proximity);
  const same = JSON.stringify(next) === JSON.stringify(hits);
  useObstacleStore.setState({ pending: null, atStart: pending === 'start', ...(same ? {} : { hits: next }) });
}
