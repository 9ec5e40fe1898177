// The studio session's frames: proximity pairs only while something shows them (the proximity lines),
// the costs of the objectives in play only, links by their world pose. Proximity is
// off by default (no distance queries per frame), on with the `proximity` command or with the flag
// every load carries (SolverClient sends its current setting with each load and after a restart).
import { beforeAll, describe, expect, it } from 'vitest';
import type { WasmApi } from '../src/solver/types';
import type { FromSolver, ToSolver } from '../src/worker/protocol';
import { createSessionHost } from '../src/worker/sessionHost';
import type { LoopClock } from '../src/worker/fixedRateLoop';
import type { CompiledProgram } from '../src/program/types';
import { greeterProgram } from './fixtures/compiledPrograms';
import { loadWasm, readRobotFile } from './helpers/wasm';
import { allParts } from '../src/worker/programParts';

let api: WasmApi;
beforeAll(async () => {
  api = await loadWasm();
});

/** A clock whose timers never fire: frames come only from `step` commands. */
const stoppedClock: LoopClock = { now: () => 0, setTimer: () => 0, clearTimer: () => {} };

function withObstacle(): CompiledProgram {
  const program = greeterProgram();
  program.objectives.push({ name: 'avoid', kind: 'CollisionAvoidance', weight: 20 });
  for (const s of Object.values(program.states)) s.weights.avoid = 20;
  program.shapes = [{ name: 'box', frame: 'world', pose: { translation: [0.45, 0, 0.45], rotation: [0, 0, 0, 1] }, type: 'Box', size: [0.1, 0.1, 0.1] }];
  return program;
}

type WithoutId<T> = T extends unknown ? Omit<T, 'id'> : never;

function host() {
  const h = createSessionHost(api, stoppedClock);
  const posted: FromSolver[] = [];
  let id = 0;
  const send = (msg: WithoutId<ToSolver>) => h.handle({ ...msg, id: ++id } as ToSolver, (m) => posted.push(m));
  const stepFrame = () => {
    send({ type: 'control', command: { type: 'step' } });
    const frame = posted.filter((m) => m.type === 'frame').at(-1);
    if (!frame || frame.type !== 'frame') throw new Error('no frame posted');
    return frame.frame.state;
  };
  return { h, send, stepFrame };
}

describe('session proximity', () => {
  const urdf = () => readRobotFile('panda/urdf/panda_collision.urdf');

  it('is off by default and follows the proximity command and the flag of each load', () => {
    const { h, send, stepFrame } = host();
    send({ type: 'loadProgram', urdf: urdf(), program: allParts(withObstacle()) });
    expect(stepFrame().proximity).toEqual([]);
    send({ type: 'control', command: { type: 'proximity', on: true } });
    expect(stepFrame().proximity.length).toBeGreaterThan(0); // the Panda's near self pairs
    send({ type: 'loadProgram', urdf: urdf(), program: allParts(withObstacle()), proximity: true }); // an edit: the same session
    expect(stepFrame().proximity.length).toBeGreaterThan(0);
    send({ type: 'control', command: { type: 'proximity', on: false } });
    expect(stepFrame().proximity).toEqual([]);
    h.dispose();
  });

  it('takes the setting with the load (a restarted worker gets it back)', () => {
    const { h, send, stepFrame } = host();
    send({ type: 'loadProgram', urdf: urdf(), program: allParts(withObstacle()), proximity: true });
    expect(stepFrame().proximity.length).toBeGreaterThan(0);
    h.dispose();
  });
});

describe('session frames', () => {
  it('list the costs of the objectives in play only (a large program’s other properties are not sent)', () => {
    const { h, send, stepFrame } = host();
    send({ type: 'loadProgram', urdf: readRobotFile('panda/urdf/panda_collision.urdf'), program: allParts(withObstacle()) });
    const costs = stepFrame().costs; // Power On: the joint limits and collision avoidance
    expect(costs.map((c) => c.name).sort()).toEqual(['avoid', 'limits']);
    expect(costs.every((c) => c.weight > 0 && Number.isFinite(c.cost))).toBe(true);
    h.dispose();
  });

  it('carry each link by its world pose and the joints as values, not what the page never reads', () => {
    const { h, send, stepFrame } = host();
    send({ type: 'loadProgram', urdf: readRobotFile('panda/urdf/panda_collision.urdf'), program: allParts(withObstacle()) });
    const state = stepFrame();
    expect(state).not.toHaveProperty('joints'); // each joint's name and value again beside jointValues
    expect(state.jointValues).toHaveLength(8); // panda_joint1…7 and the first finger (the second mimics it)
    expect(state.frames.map((f) => f.link)).toContain('panda_hand');
    for (const f of state.frames) expect(Object.keys(f).sort()).toEqual(['link', 'world']); // no pose in the parent's frame
    h.dispose();
  });
});
