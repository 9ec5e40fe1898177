// The solver class through the built wasm package: solving frames, `forward(joints)` and
// `collisionPairs()`.
import { describe, expect, it } from 'vitest';
import type { CollisionPair, LinkFrame, ObjectiveSpec, Solver, SolverConfig, Vec3 } from '../src/solver/types';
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
const make = async (): Promise<Solver> => new (await loadWasm()).Solver(config());

const reachObjectives: ObjectiveSpec[] = [
  { name: 'reach', kind: 'PositionMatch', link: 'panda_hand', weight: 50, goal: { type: 'Translation', value: [0.45, 0.15, 0.45] } },
  { name: 'joint limits', kind: 'JointLimits', weight: 10 },
  { name: 'smoothness', kind: 'JointVelocityMinimization', weight: 5 },
];
const reacher = async () => new (await loadWasm()).Solver({ urdf: readRobotFile('panda/urdf/panda.urdf'), objectives: reachObjectives });
const thrown = (f: () => unknown): Error => {
  try {
    f();
  } catch (e) {
    return e as Error;
  }
  throw new Error('expected an error');
};

describe('solving frames', () => {
  it('announces the actuated joints and the objectives in order', async () => {
    const solver = await reacher();
    expect(solver.jointNames().slice(0, 7)).toEqual([1, 2, 3, 4, 5, 6, 7].map((i) => `panda_joint${i}`));
    expect(solver.objectiveNames()).toEqual(['reach', 'joint limits', 'smoothness']);
    solver.free();
  });

  it('moves the hand onto a reachable target over a few frames', async () => {
    const solver = await reacher();
    const target: Vec3 = [0.4, 0.1, 0.5];
    const states = Array.from({ length: 60 }, (_, i) => solver.solve({ time: i / 60, goals: { reach: { type: 'Translation', value: target } } }));
    const hand = states[59].frames.find((f) => f.link === 'panda_hand')!.world.translation;
    expect(Math.hypot(...hand.map((v, k) => v - target[k]))).toBeLessThan(0.01);
    solver.free();
  });

  it('rejects a NaN goal and changes nothing: the next frame is bit-identical', async () => {
    const run = async (withBadGoal: boolean) => {
      const solver = await reacher();
      solver.solve({ time: 0 });
      if (withBadGoal) {
        const bad = () => solver.solve({ time: 0.1, goals: { reach: { type: 'Translation', value: [NaN, 0, 0] } } });
        expect(thrown(bad).name).toBe('invalidNumber');
      }
      const next = solver.solve({ time: 0.1 }).jointValues;
      solver.free();
      return next;
    };
    expect(await run(true)).toEqual(await run(false));
  });

  it('names the closest links when an objective’s link is unknown', async () => {
    const { Solver } = await loadWasm();
    const e = thrown(() => new Solver({ urdf: readRobotFile('panda/urdf/panda.urdf'), objectives: [{ name: 'x', kind: 'PositionMatch', link: 'panda_hnd' }] }));
    expect(e.name).toBe('unknownLink');
    expect(e.message).toContain("unknown link 'panda_hnd'");
    expect(e.message).toContain('panda_hand');
  });
});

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
