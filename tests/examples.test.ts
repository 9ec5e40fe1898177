// The shipped example programs: they parse, compile, and validate cleanly against the real robots'
// RobotInfo from the real wasm build (inspectUrdf), and the solver accepts their objectives.
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { compileProgram, urdfHasCollision } from '../src/program/compile';
import { parseProgram } from '../src/program/parseProgram';
import { validateProgram } from '../src/program/validate';
import type { WasmApi } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

const root = new URL('../', import.meta.url);
const example = (name: string) => readFileSync(fileURLToPath(new URL(`public/examples/${name}`, root)), 'utf8');
const robotInstalled = (path: string) => existsSync(fileURLToPath(new URL(`robots/${path}`, root)));

let wasm: WasmApi;
beforeAll(async () => {
  wasm = await loadWasm();
});

const cases = [
  { file: 'cobot.brio.json', preset: 'panda', urdf: 'panda/urdf/panda.urdf' },
  { file: 'kiosk.brio.json', preset: 'pepper', urdf: 'pepper/pepper.urdf' },
];

describe.each(cases)('example $file', ({ file, preset, urdf }) => {
  const parsed = parseProgram(example(file));

  it('passes the schema and names its robot preset', () => {
    expect(parsed.ok ? [] : parsed.issues).toEqual([]);
    if (parsed.ok) expect(parsed.program.robot).toEqual({ preset });
  });

  it.skipIf(!robotInstalled(urdf))(
    `validates cleanly against the real ${preset}'s RobotInfo (skipped when robots/${urdf} is not installed: run node scripts/setup.mjs)`,
    () => {
      if (!parsed.ok) throw new Error('does not parse');
      const info = wasm.inspectUrdf(readRobotFile(urdf));
      expect(validateProgram(parsed.program, info)).toEqual([]);
    },
  );

  it.skipIf(!robotInstalled(urdf))(`compiles to objectives the real solver builds and solves for every state`, () => {
    if (!parsed.ok) throw new Error('does not parse');
    const text = readRobotFile(urdf);
    const compiled = compileProgram(parsed.program, { robotHasCollision: urdfHasCollision(text) });
    expect(Object.keys(compiled.states)).toEqual(parsed.program.states.map((s) => s.id));
    const solver = new wasm.Solver({ urdf: text, objectives: compiled.objectives, rootBounds: compiled.rootBounds, shapes: compiled.shapes });
    for (const state of Object.values(compiled.states)) {
      const solved = solver.solve({ time: 0.1, goals: state.goals, weights: state.weights });
      expect(solved.jointValues.every(Number.isFinite)).toBe(true);
    }
    solver.free();
  });
});
