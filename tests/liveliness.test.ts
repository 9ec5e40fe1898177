// Liveliness reaches the amplitude the designer set (docs: src/.../noise.rs, liveliness.rs): on the
// Panda with the studio's default smoothness and joint-limit weights, over 10 s at 60 Hz, the
// motion of each kind spans 2 × amplitude within ±20 %, stays smooth, and yields to a stronger goal.
import { describe, expect, it } from 'vitest';
import type { ObjectiveSpec, SolverState } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

const ready = { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, panda_joint7: 0.785 };
const baseline: ObjectiveSpec[] = [
  { name: '__baseline_joint_limits', kind: 'JointLimits', weight: 10 },
  { name: '__baseline_smoothness', kind: 'SmoothnessMacro', joints: true, origin: true, links: true, weight: 10 },
];
const FRAMES = 600; // 10 s

async function run(lively: ObjectiveSpec, extra: ObjectiveSpec[] = [], goals = {}): Promise<SolverState[]> {
  const { Solver } = await loadWasm();
  const solver = new Solver({
    urdf: readRobotFile('panda/urdf/panda_collision.urdf'),
    objectives: [...baseline, ...extra, lively],
    initialJoints: ready,
    options: { seed: 7 },
  });
  const states = Array.from({ length: FRAMES }, (_, i) => solver.solve({ time: i / 60, goals }));
  solver.free();
  return states;
}

const span = (v: number[]) => Math.max(...v) - Math.min(...v);
const hand = (s: SolverState) => s.frames.find((f) => f.link === 'panda_hand')!.world;
const joint = (s: SolverState, name: string) => s.joints.find((j) => j.name === name)!.value;

/** Largest second difference over the typical one: no acceleration spikes. */
function spikiness(v: number[]): number {
  const acc = v.slice(2).map((x, i) => Math.abs(x - 2 * v[i + 1] + v[i]));
  const typical = [...acc].sort((a, b) => a - b)[Math.floor(acc.length * 0.9)];
  return Math.max(...acc) / typical;
}

function expectSpan(series: number[], amplitude: number) {
  const ratio = span(series) / (2 * amplitude);
  expect(ratio, `span ${span(series)} for ±${amplitude}`).toBeGreaterThan(0.8);
  expect(ratio).toBeLessThan(1.2);
  expect(spikiness(series)).toBeLessThan(4);
}

describe('liveliness reaches its amplitude with the default smoothness', () => {
  it('Position Liveliness: each axis of the hand spans ±amplitude', async () => {
    const a = 0.05;
    const states = await run({
      name: 'sway',
      kind: 'PositionLiveliness',
      link: 'panda_hand',
      frequency: 0.5,
      weight: 50,
      goal: { type: 'Size', value: [a, a, a] },
    });
    for (const k of [0, 1, 2])
      expectSpan(
        states.map((s) => hand(s).translation[k]),
        a,
      );
  });

  it('Orientation Liveliness: the hand turns ±amplitude about each world axis', async () => {
    const a = 0.15;
    const states = await run({
      name: 'turn',
      kind: 'OrientationLiveliness',
      link: 'panda_hand',
      frequency: 0.5,
      weight: 50,
      goal: { type: 'Size', value: [a, a, a] },
    });
    // Rotation vectors relative to the first frame (small angles: per-axis angles).
    const q0 = hand(states[0]).rotation;
    const rel = states.map((s) => {
      const q = hand(s).rotation; // q · q0⁻¹
      const [x, y, z, w] = [
        q[3] * -q0[0] + q[0] * q0[3] + q[1] * -q0[2] - q[2] * -q0[1],
        q[3] * -q0[1] - q[0] * -q0[2] + q[1] * q0[3] + q[2] * -q0[0],
        q[3] * -q0[2] + q[0] * -q0[1] - q[1] * -q0[0] + q[2] * q0[3],
        q[3] * q0[3] - q[0] * -q0[0] - q[1] * -q0[1] - q[2] * -q0[2],
      ];
      return [x, y, z].map((v) => (2 * v) / Math.sign(w || 1));
    });
    for (const k of [0, 1, 2])
      expectSpan(
        rel.map((r) => r[k]),
        a,
      );
  });

  it('Joint Liveliness: the joint spans ±amplitude', async () => {
    const a = 0.2;
    const states = await run({ name: 'wag', kind: 'JointLiveliness', joint: 'panda_joint1', frequency: 0.5, weight: 50, goal: { type: 'Scalar', value: a } });
    expectSpan(
      states.map((s) => joint(s, 'panda_joint1')),
      a,
    );
  });

  it('Relative Motion Liveliness: the distance between two links spans ±amplitude', async () => {
    const a = 0.04;
    const states = await run({
      name: 'breathe',
      kind: 'RelativeMotionLiveliness',
      link1: 'panda_hand',
      link2: 'panda_link0',
      frequency: 0.5,
      weight: 50,
      goal: { type: 'Scalar', value: a },
    });
    const d = states.map((s) => {
      const p = hand(s).translation;
      const b = s.frames.find((f) => f.link === 'panda_link0')!.world.translation;
      return Math.hypot(p[0] - b[0], p[1] - b[1], p[2] - b[2]);
    });
    expectSpan(d, a);
  });

  it('yields to a higher-priority goal: a stronger Position Match keeps the hand near its target', async () => {
    const target: [number, number, number] = [0.4, 0.1, 0.5];
    const states = await run(
      { name: 'sway', kind: 'PositionLiveliness', link: 'panda_hand', frequency: 0.5, weight: 5, goal: { type: 'Size', value: [0.05, 0.05, 0.05] } },
      [{ name: 'reach', kind: 'PositionMatch', link: 'panda_hand', weight: 50 }],
      { reach: { type: 'Translation', value: target } },
    );
    const errors = states.slice(120).map((s) => Math.hypot(...hand(s).translation.map((v, k) => v - target[k])));
    expect(Math.max(...errors)).toBeLessThan(0.02);
  });
});
