// The allocation-free State path (issue 15): `solveInto` overwrites the previous State in place and
// gives exactly the values `solve` gives, proximity included; the worker's session uses it.
import { beforeAll, describe, expect, it } from 'vitest';
import { PlaybackSession } from '../src/playback/session';
import { reusingSolver } from '../src/worker/sessionHost';
import type { ShapeSpec, SolveInput, SolverConfig, SolverState, WasmApi } from '../src/solver/types';
import { greeterProgram } from './fixtures/compiledPrograms';
import { loadWasm, readRobotFile } from './helpers/wasm';

let api: WasmApi;
beforeAll(async () => {
  api = await loadWasm();
});

const box = (name: string, x: number, y: number, z: number): ShapeSpec => ({
  name,
  frame: 'world',
  pose: { translation: [x, y, z], rotation: [0, 0, 0, 1] },
  type: 'Box',
  size: [0.05, 0.05, 0.05],
});
const config = (): SolverConfig => ({
  urdf: readRobotFile('panda/urdf/panda_collision.urdf'),
  objectives: [
    { name: 'reach', weight: 50, kind: 'PositionMatch', link: 'panda_hand' },
    { name: 'avoid', weight: 20, kind: 'CollisionAvoidance' },
    { name: 'smooth', weight: 10, kind: 'SmoothnessMacro', joints: true, origin: false, links: true },
  ],
  initialJoints: { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571 },
  shapes: [box('near', 0.45, 0.1, 0.45), box('far', 0.3, -0.3, 0.8)],
});

describe('solveInto', () => {
  it('writes the same State as solve into one reused object, as proximity pairs come and go', () => {
    const fresh = new api.Solver(config());
    const reused = new api.Solver(config());
    let state: SolverState | null = null;
    let first: SolverState | null = null;
    const proximityCounts = new Set<number>();
    for (let i = 0; i < 60; i++) {
      const input: SolveInput = {
        time: i / 60,
        proximity: true,
        goals: { reach: { type: 'Translation', value: [0.4, 0.1 * Math.cos(i / 8), 0.5] } },
        ...(i === 20 ? { shapeUpdates: [{ op: 'add', shape: box('late', 0.4, 0.15, 0.5) }] } : {}),
        ...(i === 40 ? { shapeUpdates: [{ op: 'delete', name: 'late' }] } : {}),
      };
      const expected = fresh.solve(input);
      state = reused.solveInto(input, state);
      first ??= state;
      expect(state).toBe(first);
      expect(JSON.stringify(state)).toBe(JSON.stringify(expected)); // same fields, order and values
      proximityCounts.add(expected.proximity.length);
    }
    expect(proximityCounts.size).toBeGreaterThan(1);
    fresh.free();
    reused.free();
  });

  it('gives a new State when none or a foreign one is passed', () => {
    const a = new api.Solver(config());
    const other = new api.Solver({ urdf: readRobotFile('ur5/urdf/ur5_robot.urdf'), objectives: [] });
    const foreign = other.solve({ time: 0 });
    const s = a.solveInto({ time: 0 }, foreign);
    expect(s).not.toBe(foreign);
    expect(s.frames.length).not.toBe(foreign.frames.length);
    expect(a.solveInto({ time: 1 / 60 }, null)).not.toBe(s);
    a.free();
    other.free();
  });

  it('plays a program in the session with the same frames as a new State per solve', () => {
    const urdf = readRobotFile('panda/urdf/panda.urdf');
    const run = (reuse: boolean) => {
      const session = new PlaybackSession((c) => (reuse ? reusingSolver(new api.Solver(c)) : new api.Solver(c)), urdf, greeterProgram());
      session.play();
      const frames = Array.from({ length: 90 }, (_, k) => {
        if (k === 40) session.fire('person approaches');
        return structuredClone(session.step(1 / 60)!.state); // what postMessage does
      });
      session.dispose();
      return frames;
    };
    expect(run(true)).toEqual(run(false));
  });
});
