// Times the built wasm package from JavaScript, per frame, boundary included.
import { performance } from 'node:perf_hooks';

export function runWasm(wasm, row) {
  const solver = new wasm.Solver(row.config);
  const timesMs = [];
  const positions = [];
  const minBoxDistance = [];
  for (const f of row.frames) {
    const t0 = performance.now();
    const state = solver.solve({ time: f.time, goals: { position: { type: 'Translation', value: f.target } } });
    timesMs.push(performance.now() - t0);
    positions.push(state.frames.find((l) => l.link === row.endEffector).world.translation);
    const d = state.proximity.filter((p) => p.shape2.startsWith('box')).map((p) => p.distance);
    minBoxDistance.push(d.length ? Math.min(...d) : null);
  }
  solver.free?.();
  return { timesMs, positions, minBoxDistance };
}
