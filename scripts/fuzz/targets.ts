// The fuzz targets, each through the real code (the wasm solver, parseProgram) and each checking
// the contract: a typed, located error or a valid finite result, and after an error the next valid
// frame bit-identical to a solver that never saw the bad call. Used by tests/fuzz.test.ts (1 000
// cases per target) and by `npm run fuzz -- --count N`.
import { isSolverErrorKind } from '../../src/worker/protocol';
import type { SolveInput, Solver, SolverConfig, SolverState, WasmApi } from '../../src/solver/types';
import { parseProgram } from '../../src/program/parseProgram';
import { mutate, mutateText, Rng } from './generate';

export type FuzzReport = { target: string; cases: number; accepted: number; refused: number; ms: number; failures: string[] };

export const ARM_URDF = `<?xml version="1.0"?>
<robot name="fuzz_arm">
  <link name="base"><collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
  <link name="l1"/><link name="l2"/><link name="hand"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="hand"/><origin xyz="0.2 0 0"/><axis xyz="1 0 0"/></joint>
</robot>`;

export function armConfig(): SolverConfig {
  return {
    urdf: ARM_URDF,
    objectives: [
      { name: 'reach', kind: 'PositionMatch', link: 'hand', weight: 50, goal: { type: 'Translation', value: [0.2, 0.1, 0.3] } },
      { name: 'turn', kind: 'OrientationMatch', link: 'hand', weight: 10, goal: { type: 'Rotation', value: [0, 0, 0, 1] } },
      { name: 'sway', kind: 'JointLiveliness', joint: 'j1', frequency: 0.5, weight: 5, goal: { type: 'Scalar', value: 0.1 } },
      { name: 'smooth', kind: 'SmoothnessMacro', weight: 10 },
      { name: 'avoid', kind: 'CollisionAvoidance', weight: 5 },
    ],
    initialJoints: { j2: 0.3 },
    shapes: [{ name: 'post', frame: 'world', type: 'Box', size: [0.1, 0.1, 0.5], pose: { translation: [0.4, 0, 0.25], rotation: [0, 0, 0, 1] } }],
    options: { seed: 3 },
  };
}

function validInput(time: number): SolveInput {
  return {
    time,
    goals: { reach: { type: 'Translation', value: [0.2, 0.1 * Math.sin(time), 0.3] } },
    weights: { sway: 5 },
    shapeUpdates: [{ op: 'move', name: 'post', pose: { translation: [0.4, 0, 0.25], rotation: [0, 0, 0, 1] } }],
  };
}

const finiteDeep = (v: unknown, depth = 0): boolean =>
  typeof v === 'number' ? Number.isFinite(v) : v && typeof v === 'object' && depth < 8 ? Object.values(v).every((x) => finiteDeep(x, depth + 1)) : true;

/** What a thrown value must be: an Error named by a solver error kind, with a short message that says where. */
function contractBreak(e: unknown, where: RegExp): string | null {
  if (!(e instanceof Error)) return `threw a non-Error ${String(e)}`;
  if (typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError) return `trapped: ${e.message}`;
  if (!isSolverErrorKind(e.name) || ['panic', 'noSolver', 'workerLost'].includes(e.name)) return `untyped ${e.name}: ${e.message}`;
  if (e.message.length === 0 || e.message.length > 1000) return `message of ${e.message.length} characters`;
  if (!where.test(e.message)) return `unlocated ${e.name}: ${e.message}`;
  return null;
}

const LOCATED = /solver config|solve input|'|time|line \d|options\.|root bound|objectives|shape|URDF|robot/;
const bits = (s: SolverState) => Array.from(new Float64Array(s.jointValues)).join(',');

function run(target: string, count: number, body: (i: number, fail: (why: string) => void) => boolean): FuzzReport {
  const started = performance.now();
  const failures: string[] = [];
  let accepted = 0;
  for (let i = 0; i < count; i++) {
    if (body(i, (why) => failures.length < 20 && failures.push(`case ${i}: ${why}`))) accepted++;
  }
  return { target, cases: count, accepted, refused: count - accepted, ms: Math.round(performance.now() - started), failures };
}

/** `solve()` with a mutated frame; after an error, the probed and a clean solver stay bit-identical. */
export function fuzzSolve(api: WasmApi, seed: number, count: number): FuzzReport {
  const rng = new Rng(seed);
  let probed: Solver, clean: Solver, time: number;
  const fresh = () => {
    probed?.free();
    clean?.free();
    [probed, clean, time] = [new api.Solver(armConfig()), new api.Solver(armConfig()), 0];
  };
  fresh();
  const report = run('solve()', count, (_, fail) => {
    time += 1 / 60;
    const bad = mutate(rng, validInput(time)) as SolveInput;
    let ok = false;
    try {
      if (!finiteDeep(probed.solve(bad))) fail('accepted with a non-finite State');
      ok = true;
    } catch (e) {
      const broken = contractBreak(e, LOCATED);
      if (broken) fail(broken);
    }
    if (ok) {
      fresh();
      return true;
    }
    time += 1 / 60;
    try {
      if (bits(probed.solve(validInput(time))) !== bits(clean.solve(validInput(time)))) fail('a failed call changed the next frame');
    } catch (e) {
      fail(`the solver is unusable after a failed call: ${(e as Error).message}`);
      fresh();
    }
    return false;
  });
  probed!.free();
  clean!.free();
  return report;
}

/** `new Solver()` with a mutated config: a typed error, or a solver whose first frame is finite. */
export function fuzzConstruct(api: WasmApi, seed: number, count: number): FuzzReport {
  const rng = new Rng(seed);
  return run('new Solver()', count, (_, fail) => {
    let solver: Solver | null = null;
    try {
      solver = new api.Solver(mutate(rng, armConfig()) as SolverConfig);
      if (!finiteDeep(solver.solve({ time: 0 } as SolveInput))) fail('accepted with a non-finite State');
      return true;
    } catch (e) {
      const broken = contractBreak(e, LOCATED);
      if (broken) fail(broken);
      return false;
    } finally {
      solver?.free();
    }
  });
}

/** `inspectUrdf()` on mutated URDF text. */
export function fuzzUrdf(api: WasmApi, seed: number, count: number): FuzzReport {
  const rng = new Rng(seed);
  return run('inspectUrdf()', count, (_, fail) => {
    try {
      api.inspectUrdf(mutateText(rng, ARM_URDF));
      return true;
    } catch (e) {
      const broken = contractBreak(e, /line \d|joint|link|URDF|XML|robot|mimic/);
      if (broken) fail(broken);
      return false;
    }
  });
}

/** `parseProgram()` on mutated program files: never throws, short messages, a Program or problems. */
export function fuzzParseProgram(programText: string, seed: number, count: number): FuzzReport {
  const rng = new Rng(seed);
  const program = JSON.parse(programText) as unknown;
  return run('parseProgram()', count, (i, fail) => {
    const mutated = mutate(rng, program);
    let text: string;
    try {
      text = i % 5 === 0 ? mutateText(rng, programText) : (JSON.stringify(mutated) ?? 'null');
    } catch {
      text = mutateText(rng, programText); // cycles, BigInts: not expressible as a file
    }
    try {
      const result = parseProgram(text);
      if (result.ok) return true;
      if (result.issues.length === 0) fail('refused without a problem');
      for (const issue of result.issues) if (issue.message.length > 400 || issue.path.length > 300) fail(`a problem of ${issue.message.length} characters`);
      return false;
    } catch (e) {
      fail(`threw ${(e as Error).name}: ${String((e as Error).message).slice(0, 100)}`);
      return false;
    }
  });
}
