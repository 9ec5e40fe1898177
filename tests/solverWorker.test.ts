// The worker's stateless requests (`inspectUrdf`, `measureProximity`: the URDF inspector's worker)
// driven through the message handler with the real wasm solver and the real Panda URDF. The
// playback session's messages are in playbackWorker.test.ts.
import { beforeAll, describe, expect, it } from 'vitest';
import { createHandler } from '../src/worker/handleMessage';
import type { FromSolver, ToSolver } from '../src/worker/protocol';
import type { ShapeSpec, SolverConfig } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

let send: (msg: ToSolver) => FromSolver;
const panda = () => readRobotFile('panda/urdf/panda_collision.urdf');
const ready = { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, panda_joint7: 0.785 };
const box = (translation: [number, number, number]): ShapeSpec => ({
  name: 'box',
  frame: 'world',
  type: 'Box',
  size: [0.1, 0.1, 0.1],
  pose: { translation, rotation: [0, 0, 0, 1] },
});
const config = (shapes: ShapeSpec[]): SolverConfig => ({ urdf: panda(), objectives: [], initialJoints: ready, shapes });

beforeAll(async () => {
  const handler = createHandler(await loadWasm());
  send = (msg) => {
    let reply: FromSolver | null = null;
    handler.handle(msg, (m) => (reply = m));
    if (!reply) throw new Error('no reply');
    return reply;
  };
});

describe('the inspector worker with the real wasm build', () => {
  it('describes a URDF with the solver’s own parser', () => {
    const reply = send({ type: 'inspectUrdf', id: 1, urdf: panda() });
    if (reply.type !== 'urdfInspected') throw new Error(reply.type);
    expect(reply.robot.jointNames.slice(0, 7)).toEqual([1, 2, 3, 4, 5, 6, 7].map((i) => `panda_joint${i}`));
  });

  it('measures the start pose: a box at the hand is listed, a far one is not', () => {
    const near = send({ type: 'measureProximity', id: 3, config: config([box([0.31, 0, 0.49])]) });
    const far = send({ type: 'measureProximity', id: 4, config: config([box([3, 3, 3])]) });
    if (near.type !== 'proximityMeasured' || far.type !== 'proximityMeasured') throw new Error(`${near.type}, ${far.type}`);
    expect(near.id).toBe(3);
    expect(near.proximity.filter((p) => p.shape1 === 'box' || p.shape2 === 'box').length).toBeGreaterThan(0);
    expect(far.proximity.filter((p) => p.shape1 === 'box' || p.shape2 === 'box')).toEqual([]);
  });

  it('returns a typed error, not a trap, for an invalid URDF', () => {
    const reply = send({ type: 'measureProximity', id: 9, config: { urdf: '<robot name="broken"><link name="a">', objectives: [] } });
    expect(reply).toMatchObject({ type: 'failed', id: 9, error: { kind: 'invalidUrdf' } });
  });

  it('names the closest links when a shape’s link is unknown', () => {
    const reply = send({ type: 'measureProximity', id: 10, config: config([{ ...box([0, 0, 0]), frame: 'panda_hnd' }]) });
    if (reply.type !== 'failed') throw new Error(reply.type);
    expect(reply.error.kind).toBe('unknownLink');
    expect(reply.error.message).toContain("unknown link 'panda_hnd'");
    expect(reply.error.message).toContain('panda_hand');
  });
});
