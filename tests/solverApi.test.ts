// `solver.forward(joints)` and `solver.collisionPairs()` through the built wasm package.
import { describe, expect, it } from 'vitest';
import type { CollisionPair, LinkFrame, SolverApi, SolverConfig } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

const ready = { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, panda_joint7: 0.785 };
const config = (): SolverConfig => ({
  urdf: readRobotFile('panda/urdf/panda_collision.urdf'),
  objectives: [
    { name: 'reach', kind: 'PositionMatch', link: 'panda_hand', weight: 50 },
    { name: 'smooth', kind: 'SmoothnessMacro', weight: 10 },
  ],
  initialJoints: ready,
});
const make = async (): Promise<SolverApi> => new (await loadWasm()).Solver(config()) as unknown as SolverApi;

describe('forward kinematics without a solve', () => {
  it('gives the frames a solve at the same joints gives, and changes nothing', async () => {
    const solver = await make();
    const state = solver.solve({ time: 0, goals: { reach: { type: 'Translation', value: [0.4, 0.1, 0.5] } } });
    const twin = await make();
    const before = twin.solve({ time: 0, goals: { reach: { type: 'Translation', value: [0.4, 0.1, 0.5] } } });
    const frames: LinkFrame[] = twin.forward(new Float64Array(state.jointValues));
    expect(frames.map((f) => f.link)).toEqual(state.frames.map((f) => f.link));
    frames.forEach((f, i) => {
      f.world.translation.forEach((v, k) => expect(v).toBeCloseTo(state.frames[i].world.translation[k], 12));
      f.local.rotation.forEach((v, k) => expect(v).toBeCloseTo(state.frames[i].local.rotation[k], 12));
    });
    // Other joints: other poses; and the solver carries on exactly as its twin.
    const moved = twin.forward(state.jointValues.map((q, i) => (i === 0 ? q + 0.5 : q)));
    expect(moved.find((f) => f.link === 'panda_hand')!.world.translation).not.toEqual(state.frames.find((f) => f.link === 'panda_hand')!.world.translation);
    expect(before.jointValues).toEqual(state.jointValues);
    const next = { time: 1 / 60, goals: { reach: { type: 'Translation' as const, value: [0.4, 0.12, 0.5] as [number, number, number] } } };
    expect(twin.solve(next).jointValues).toEqual(solver.solve(next).jointValues);
  });

  it('refuses a wrong count or a non-finite value with a typed error', async () => {
    const solver = await make();
    const name = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        return [(e as Error).name, (e as Error).message];
      }
      return null;
    };
    expect(name(() => solver.forward([0, 1]))).toEqual(['invalidInput', expect.stringContaining(`expected ${solver.jointNames().length} joint values`)]);
    expect(name(() => solver.forward(solver.jointNames().map((_, i) => (i === 3 ? NaN : 0))))?.[0]).toBe('invalidNumber');
  });
});

describe('collision pairs', () => {
  it('lists every link pair with bodies: checked, or excluded with its reason', async () => {
    const pairs: CollisionPair[] = (await make()).collisionPairs();
    const reasons = new Set(pairs.map((p) => p.excluded));
    expect(reasons).toContain(null);
    expect(reasons).toContain('adjacent');
    const find = (a: string, b: string) => pairs.find((p) => (p.link1 === a && p.link2 === b) || (p.link1 === b && p.link2 === a));
    expect(find('panda_link1', 'panda_link2')).toMatchObject({ checked: false, excluded: 'adjacent' });
    expect(find('panda_link0', 'panda_hand')).toMatchObject({ checked: true, excluded: null });
    for (const p of pairs) expect(p.checked).toBe(p.excluded === null);
  });
});
