// The worker's message handler driven with the real wasm solver and the real Panda URDF.
import { beforeAll, describe, expect, it } from 'vitest';
import { createHandler } from '../src/worker/handleMessage';
import type { FromSolver, ToSolver } from '../src/worker/protocol';
import type { ObjectiveSpec, SolverState } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

let send: (msg: ToSolver) => FromSolver;
const reachObjectives = (link: string): ObjectiveSpec[] => [
  { name: 'reach', kind: 'PositionMatch', link, weight: 50, goal: { type: 'Translation', value: [0.45, 0.15, 0.45] } },
  { name: 'joint limits', kind: 'JointLimits', weight: 10 },
  { name: 'smoothness', kind: 'JointVelocityMinimization', weight: 5 },
];
const panda = () => readRobotFile('panda/urdf/panda.urdf');

beforeAll(async () => {
  const handler = createHandler(await loadWasm());
  send = (msg) => {
    let reply: FromSolver | null = null;
    handler.handle(msg, (m) => (reply = m));
    if (!reply) throw new Error('no reply');
    return reply;
  };
});

function distance(a: number[], b: number[]) {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

describe('solver worker with the real wasm build', () => {
  it('creates a Panda solver and announces its joints', () => {
    const reply = send({ type: 'createSolver', id: 1, config: { urdf: panda(), objectives: reachObjectives('panda_hand') } });
    expect(reply.type).toBe('solverCreated');
    if (reply.type !== 'solverCreated') return;
    expect(reply.robot.jointNames.slice(0, 7)).toEqual([1, 2, 3, 4, 5, 6, 7].map((i) => `panda_joint${i}`));
    expect(reply.objectiveNames).toEqual(['reach', 'joint limits', 'smoothness']);
  });

  it('moves the hand onto a reachable target over a few frames', () => {
    send({ type: 'createSolver', id: 1, config: { urdf: panda(), objectives: reachObjectives('panda_hand') } });
    const target = [0.4, 0.1, 0.5];
    let state: SolverState | null = null;
    for (let i = 0; i < 60; i++) {
      const reply = send({ type: 'solve', id: 2 + i, input: { time: i / 60, goals: { reach: { type: 'Translation', value: target as [number, number, number] } } } });
      expect(reply.type).toBe('solved');
      if (reply.type === 'solved') state = reply.state;
    }
    const hand = state!.frames.find((f) => f.link === 'panda_hand')!;
    expect(distance(hand.world.translation, target)).toBeLessThan(0.01);
  });

  it('returns a typed error, not a trap, for an invalid URDF', () => {
    const reply = send({ type: 'createSolver', id: 9, config: { urdf: '<robot name="broken"><link name="a">', objectives: [] } });
    expect(reply).toMatchObject({ type: 'failed', id: 9, error: { kind: 'invalidUrdf' } });
  });

  it('names the closest links when a link is unknown', () => {
    const reply = send({
      type: 'createSolver', id: 10,
      config: { urdf: panda(), objectives: [{ name: 'x', kind: 'PositionMatch', link: 'panda_hnd' }] },
    });
    expect(reply.type).toBe('failed');
    if (reply.type !== 'failed') return;
    expect(reply.error.kind).toBe('unknownLink');
    expect(reply.error.message).toContain("unknown link 'panda_hnd'");
    expect(reply.error.message).toContain('panda_hand');
  });

  it('rejects a NaN goal and changes nothing', () => {
    const run = (withBadGoal: boolean) => {
      send({ type: 'createSolver', id: 11, config: { urdf: panda(), objectives: reachObjectives('panda_hand') } });
      send({ type: 'solve', id: 12, input: { time: 0 } });
      if (withBadGoal) {
        const bad = send({ type: 'solve', id: 13, input: { time: 0.1, goals: { reach: { type: 'Translation', value: [NaN, 0, 0] } } } });
        expect(bad).toMatchObject({ type: 'failed', error: { kind: 'invalidNumber' } });
      }
      const next = send({ type: 'solve', id: 14, input: { time: 0.1 } });
      if (next.type !== 'solved') throw new Error(next.type);
      return next.state.jointValues;
    };
    // The failed request left goals and state untouched: the next frame is bit-identical.
    expect(run(true)).toEqual(run(false));
  });

  it('reports a wrong goal type by name', () => {
    send({ type: 'createSolver', id: 15, config: { urdf: panda(), objectives: reachObjectives('panda_hand') } });
    const reply = send({ type: 'solve', id: 16, input: { time: 0, goals: { reach: { type: 'Scalar', value: 1 } } } });
    expect(reply).toMatchObject({ type: 'failed', error: { kind: 'wrongGoalType' } });
  });

  it('answers a solve before any solver exists with noSolver', async () => {
    const fresh = createHandler(await loadWasm());
    let reply: FromSolver | null = null;
    fresh.handle({ type: 'solve', id: 1, input: { time: 0 } }, (m) => (reply = m));
    expect(reply).toMatchObject({ type: 'failed', error: { kind: 'noSolver' } });
  });
});
