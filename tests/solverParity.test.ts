// The scenario both bindings are held to: tests/fixtures/parity.scenario.json (every preset robot,
// 20 frames with goal, weight and shape changes; and one failing input per error case) run through
// the wasm package must give exactly tests/fixtures/parity.expected.json, and so must the Python
// package (python/tests/test_parity.py reads the same two files): same states to the last bit, same
// error kinds and messages. Regenerate after an intended solver change with
//   BRIO_UPDATE_PARITY=1 npx vitest run tests/solverParity.test.ts
import { readFileSync, writeFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { SolveInput, SolverConfig, SolverState as State } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

type RobotCase = { robot: string; config: Omit<SolverConfig, 'urdf'>; frames: SolveInput[] };
type ErrorCase = { name: string; robot?: string; urdf?: string; config: Omit<SolverConfig, 'urdf'>; solves?: SolveInput[] };
type Scenario = { robots: RobotCase[]; errors: ErrorCase[] };
type FrameSummary = Pick<State, 'jointValues' | 'totalCost' | 'iterations' | 'converged'>;
export type Expected = {
  robots: { robot: string; frames: FrameSummary[]; last: State }[];
  errors: { name: string; kind: string; message: string }[];
};

const fixture = (name: string) => new URL(`fixtures/${name}`, import.meta.url);
const scenario: Scenario = JSON.parse(readFileSync(fixture('parity.scenario.json'), 'utf8'));
const catalog: { robots: { id: string; urdf: string }[] } = JSON.parse(readFileSync(new URL('../robots/catalog.json', import.meta.url), 'utf8'));
const urdfOf = (id: string) => readRobotFile(`${id}/${catalog.robots.find((r) => r.id === id)!.urdf}`);

async function run(): Promise<Expected> {
  const wasm = await loadWasm();
  const robots = scenario.robots.map(({ robot, config, frames }) => {
    const solver = new wasm.Solver({ urdf: urdfOf(robot), ...config });
    const states: State[] = frames.map((input) => solver.solve(input));
    const summary = states.map(({ jointValues, totalCost, iterations, converged }) => ({ jointValues, totalCost, iterations, converged }));
    return { robot, frames: summary, last: states[states.length - 1] };
  });
  const errors = scenario.errors.map((c) => {
    try {
      const solver = new wasm.Solver({ urdf: c.urdf ?? urdfOf(c.robot!), ...c.config });
      for (const input of c.solves ?? []) solver.solve(input);
    } catch (e) {
      return { name: c.name, kind: (e as Error).name, message: (e as Error).message };
    }
    throw new Error(`error case '${c.name}' did not fail`);
  });
  return { robots, errors };
}

describe('the parity fixture shared with the Python package', () => {
  it('the wasm package gives exactly the stored states and errors', async () => {
    // Through JSON as stored (exact for every finite double; -0 becomes 0).
    const actual: Expected = JSON.parse(JSON.stringify(await run()));
    if (process.env.BRIO_UPDATE_PARITY) writeFileSync(fixture('parity.expected.json'), JSON.stringify(actual) + '\n');
    const expected: Expected = JSON.parse(readFileSync(fixture('parity.expected.json'), 'utf8'));
    expect(actual.errors).toEqual(expected.errors);
    expect(actual.robots.length).toBe(expected.robots.length);
    actual.robots.forEach((r, i) => expect(r).toEqual(expected.robots[i]));
    // Every error kind is among the cases.
    expect(new Set(actual.errors.map((e) => e.kind))).toEqual(
      new Set([
        'invalidUrdf',
        'unsupportedJoint',
        'emptyRobot',
        'unknownLink',
        'unknownJoint',
        'unknownObjective',
        'duplicateObjective',
        'wrongGoalType',
        'invalidNumber',
        'invalidInput',
        'tooLarge',
      ]),
    );
  });
});
