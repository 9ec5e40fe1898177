// Walks ARCHITECTURE.md's "Adding an objective" recipe against the real wasm build: the behaviour
// catalog (src/program/behaviors.ts) holds exactly the objective kinds the Rust solver builds
// (`objectiveKinds()`, read from its deserializer), and every record's goal type is the one the
// solver takes. A kind added on one side only fails here.
import { beforeAll, describe, expect, it } from 'vitest';
import { BEHAVIOR_LIST, BEHAVIORS, newBehavior } from '../src/program/behaviors';
import type { Goal, GoalType, RobotInfo, WasmApi } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

const URDF = 'panda/urdf/panda.urdf';
let wasm: WasmApi;
let rustKinds: string[];
let robot: RobotInfo;
let urdf: string;

beforeAll(async () => {
  wasm = await loadWasm();
  rustKinds = wasm.objectiveKinds();
  urdf = readRobotFile(URDF);
  robot = wasm.inspectUrdf(urdf);
});

/** A goal of a type other than `type` (any type when null). */
function goalNotOf(type: GoalType | null): Goal {
  return type === 'Scalar' ? { type: 'Translation', value: [0, 0, 0] } : { type: 'Scalar', value: 0 };
}

/** The error a solve with `goal` for the objective `probe` throws, as `name: message`, or null. */
function solveError(solver: ReturnType<typeof build>, goal: Goal): string | null {
  try {
    solver.solve({ time: 1 / 60, goals: { probe: goal } });
    return null;
  } catch (e) {
    return e instanceof Error ? `${e.name}: ${e.message}` : String(e);
  }
}

function build(kind: (typeof BEHAVIOR_LIST)[number]['kind']) {
  const names = { links: robot.links, joints: robot.jointNames, endEffector: 'panda_hand' };
  const { behavior, goal } = newBehavior(kind, names);
  return new wasm.Solver({ urdf, objectives: [{ name: 'probe', weight: 1, ...behavior, ...(goal ? { goal } : {}) }] });
}

describe('the behaviour catalog and the Rust objective kinds', () => {
  it('has a record for every Rust kind and no record without one', () => {
    const catalog = Object.keys(BEHAVIORS);
    expect({ inTheCatalogOnly: catalog.filter((k) => !rustKinds.includes(k)), inRustOnly: rustKinds.filter((k) => !catalog.includes(k)) }).toEqual({
      inTheCatalogOnly: [],
      inRustOnly: [],
    });
    expect(rustKinds.length).toBeGreaterThan(0);
  });

  it.each(BEHAVIOR_LIST.map((b) => [b.kind, b] as const))(
    '%s: the solver builds it with its default goal and takes the goal type its record names',
    (_, record) => {
      const solver = build(record.kind);
      try {
        const state = solver.solve({ time: 1 / 60 });
        expect(state.jointValues.every(Number.isFinite)).toBe(true);
        const wrong = goalNotOf(record.goalType);
        expect(solveError(solver, wrong)).toBe(`wrongGoalType: objective 'probe' takes a ${record.goalType ?? 'no'} goal, got ${wrong.type}`);
        if (record.goal) expect(solveError(solver, record.goal.start({}))).toBeNull();
      } finally {
        solver.free();
      }
    },
  );
});
