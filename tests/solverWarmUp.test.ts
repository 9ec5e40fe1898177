// The package's warm-up (issue 15): it runs every objective kind and shape type without error, and a
// solver built after it gives exactly the values it gives without it (the warm-up has its own solver).
import { describe, expect, it } from 'vitest';
import type { WasmApi } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

const trajectory = (api: WasmApi) => {
  const solver = new api.Solver({
    urdf: readRobotFile('panda/urdf/panda.urdf'),
    objectives: [
      { name: 'reach', weight: 50, kind: 'PositionMatch', link: 'panda_hand' },
      { name: 'smooth', weight: 10, kind: 'SmoothnessMacro', joints: true, origin: false, links: true },
      { name: 'limits', weight: 10, kind: 'JointLimits' },
    ],
    initialJoints: { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571 },
  });
  const states = Array.from({ length: 30 }, (_, i) =>
    solver.solve({ time: i / 60, goals: { reach: { type: 'Translation', value: [0.4, 0.05 * Math.cos(i / 10), 0.5] } } }),
  );
  solver.free();
  return states;
};

describe('warmUp', () => {
  it('solves its scenario (every objective kind, every shape type, shape updates) and changes no later result', async () => {
    const api = await loadWasm();
    const before = trajectory(api);
    expect(Number.isFinite(api.warmUp(200))).toBe(true);
    expect(trajectory(api)).toEqual(before);
  });
});
