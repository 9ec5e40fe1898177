// Times the built wasm package from JavaScript, per frame, boundary included. By default each solve
// writes into the previous State (`solveInto`, the worker's path: no object tree per frame);
// `freshState` builds a new State per solve (`solve`, as before issue 15).
import { performance } from 'node:perf_hooks';

/** A frame's solve input: recorded as a whole (the example rows), or the circle's target. */
export const frameInput = (f) => f.input ?? { time: f.time, goals: { position: { type: 'Translation', value: f.target } } };

/**
 * The timed solves do not ask for proximity reports (nobody reads them there); rows with world
 * boxes get their clearance from a second, untimed solver fed the same inputs with `proximity: true`
 * (the solver is deterministic, and proximity reports do not change the solve).
 */
export function runWasm(wasm, row, { freshState = false } = {}) {
  const solver = new wasm.Solver(row.config);
  const probe = row.config.shapes.some((s) => s.frame === 'world') ? new wasm.Solver(row.config) : null;
  const timesMs = [];
  const positions = [];
  const minBoxDistance = [];
  const iterations = [];
  let state = null;
  for (const f of row.frames) {
    const input = frameInput(f);
    const t0 = performance.now();
    state = freshState ? solver.solve(input) : solver.solveInto(input, state);
    timesMs.push(performance.now() - t0);
    iterations.push(state.iterations);
    positions.push([...state.frames.find((l) => l.link === row.endEffector).world.translation]);
    const d = probe
      ? probe
          .solve({ ...input, proximity: true })
          .proximity.filter((p) => p.shape2.startsWith('box'))
          .map((p) => p.distance)
      : [];
    minBoxDistance.push(d.length ? Math.min(...d) : null);
  }
  solver.free?.();
  probe?.free?.();
  return { timesMs, positions, minBoxDistance, iterations };
}
