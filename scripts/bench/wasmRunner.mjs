// Times the built wasm package from JavaScript, per frame, boundary included. By default each solve
// writes into the previous State (`solveInto`, the worker's path: no object tree per frame);
// `freshState` builds a new State per solve (`solve`, as before issue 15).
import { performance } from 'node:perf_hooks';

export function runWasm(wasm, row, { freshState = false } = {}) {
  const solver = new wasm.Solver(row.config);
  const timesMs = [];
  const positions = [];
  const minBoxDistance = [];
  let state = null;
  for (const f of row.frames) {
    const input = { time: f.time, goals: { position: { type: 'Translation', value: f.target } } };
    const t0 = performance.now();
    state = freshState ? solver.solve(input) : solver.solveInto(input, state);
    timesMs.push(performance.now() - t0);
    positions.push([...state.frames.find((l) => l.link === row.endEffector).world.translation]);
    const d = state.proximity.filter((p) => p.shape2.startsWith('box')).map((p) => p.distance);
    minBoxDistance.push(d.length ? Math.min(...d) : null);
  }
  solver.free?.();
  return { timesMs, positions, minBoxDistance };
}
