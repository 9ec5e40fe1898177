// Solver workers started before they are needed: main.tsx starts them first thing, so the wasm
// download and compile run in parallel with the app's start-up instead of after the robot loads.
// Two kinds: the solve loop's (warms the solver up before `ready`) and the URDF inspector's (named,
// skips the warm-up: it only parses and measures).
import { INSPECTOR_WORKER_NAME } from './protocol';

type Kind = 'solver' | 'inspector';

const spawn = (kind: Kind) =>
  new Worker(new URL('./solver.worker.ts', import.meta.url), { type: 'module', name: kind === 'inspector' ? INSPECTOR_WORKER_NAME : 'solver' });

const spare: Record<Kind, Worker[]> = { solver: [], inspector: [] };

/** Starts one worker of each kind now. */
export function prewarmSolverWorkers() {
  for (const kind of ['solver', 'inspector'] as const) if (spare[kind].length === 0) spare[kind].push(spawn(kind));
}

/** A started solve-loop worker if one is waiting, else a new one. */
export function takeSolverWorker(): Worker {
  return spare.solver.shift() ?? spawn('solver');
}

/** A started URDF-inspector worker (no solver warm-up) if one is waiting, else a new one. */
export function takeInspectorWorker(): Worker {
  return spare.inspector.shift() ?? spawn('inspector');
}
