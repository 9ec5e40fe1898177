// Every behaviour of the studio's catalog, added as the studio adds it (the editor's action: its
// parameters filled from the robot's names, its goal from the robot's solved pose), compiled, built
// by the real wasm solver and solved on the Panda preset. A catalog parameter or default goal that
// drifts from the Rust objectives fails here (the kinds and goal types: tests/catalog.test.ts).
import { beforeAll, describe, expect, it } from 'vitest';
import { BEHAVIOR_LIST, type BehaviorInfo } from '../src/program/behaviors';
import { compileProgram, urdfHasCollision } from '../src/program/compile';
import { newProgram } from '../src/program/newProgram';
import { findPreset } from '../src/robots/catalog';
import { liveStore } from '../src/store/liveStore';
import { addBehaviorAt, addStateAt } from '../src/store/programActions';
import { useProgramStore } from '../src/store/programStore';
import { useRobotStore } from '../src/store/robotStore';
import type { ObjectiveKindName, WasmApi } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

const preset = findPreset('panda')!;
let api: WasmApi;
let urdf: string;

beforeAll(async () => {
  api = await loadWasm();
  urdf = readRobotFile(`panda/${preset.urdf}`);
  // The stores as the studio has them once the Panda is loaded and its first frame solved.
  const start = new api.Solver({ urdf, objectives: [] });
  liveStore.setState({ lastState: start.solve({ time: 0 }) });
  start.free();
  useRobotStore.setState({ info: api.inspectUrdf(urdf), endEffector: preset.endEffector });
});

/** A new program after the editor adds a state and `kind` into it, compiled for the solver. */
function programWith(kind: ObjectiveKindName) {
  useProgramStore.setState({ program: newProgram({ preset: preset.id }) });
  const stateId = addStateAt('state', { x: 260, y: 120 });
  const id = stateId && addBehaviorAt(kind, { stateId, groupId: null });
  if (!id) throw new Error(`the editor refused to add ${kind}`);
  const compiled = compileProgram(useProgramStore.getState().program, { robotHasCollision: urdfHasCollision(urdf) });
  return { id, compiled };
}

describe.each(BEHAVIOR_LIST)('the catalog behaviour $kind', (behavior: BehaviorInfo) => {
  it('is built with its default parameters and goal by the real solver, and solves every state', () => {
    const { id, compiled } = programWith(behavior.kind);
    const spec = compiled.objectives.find((o) => o.name === id)!;
    expect(spec.kind).toBe(behavior.kind);
    expect(spec.goal?.type ?? null).toBe(behavior.goalType);
    const solver = new api.Solver({ urdf, objectives: compiled.objectives, rootBounds: compiled.rootBounds, shapes: compiled.shapes });
    try {
      expect(solver.objectiveNames()).toContain(id);
      for (const state of Object.values(compiled.states)) {
        const solved = solver.solve({ time: 0.1, goals: state.goals, weights: state.weights });
        expect(solved.jointValues.every(Number.isFinite)).toBe(true);
      }
    } finally {
      solver.free();
    }
  });
});
