// Solver workers started before they are needed: main.tsx starts them first thing, so the wasm
// download and compile run in parallel with the app's start-up instead of after the robot loads.
const spawn = () => new Worker(new URL('./solver.worker.ts', import.meta.url), { type: 'module' });

const spare: Worker[] = [];

/** Starts `count` workers now (the URDF inspector's and the solve loop's). */
export function prewarmSolverWorkers(count: number) {
  while (spare.length < count) spare.push(spawn());
}

/** A started worker if one is waiting, else a new one. */
export function takeSolverWorker(): Worker {
  return spare.shift() ?? spawn();
}
