// Benchmark rows in the studio's own configuration, built from the app's sources (loaded through
// Vite by studioScenarios.mjs):
// - `studio-collision` per preset: the URDF's primitives plus the link shapes the studio fits
//   (`robots/<id>/collision-shapes.json` through `solverLinkShapes`, as `compileForRobot` joins
//   them), core tracking + Collision Avoidance + 20 world boxes clear of the unobstructed path;
// - `studio-nohulls` per preset: the same without the fitted link shapes (the tracking reference);
// - `example-kiosk` / `example-cobot`: the shipped examples played headless with the fixtures'
//   events, every solve input recorded as the studio's session sends it, replayed per frame.
import { readFileSync } from 'node:fs';
import { compileForRobot } from '../../src/playback/compileForRobot';
import { runHeadless } from '../../src/playback/runHeadless';
import { parseProgram } from '../../src/program/parseProgram';
import { loadRobot } from '../../src/robots/loadRobot';
import { solverLinkShapes } from '../../src/robots/collision/solverShapes';
import type { ShapeSpec, SolveInput, Solver, SolverConfig } from '../../src/solver/types';
import { loadSolverApi, readServedFile } from '../play/nodeSolver';

const root = new URL('../../', import.meta.url);
const catalog = JSON.parse(readFileSync(new URL('robots/catalog.json', root), 'utf8')) as { robots: { id: string }[] };

/** A pose away from singularities for the circle; presets not listed start at their zero pose. */
const UR_READY = { shoulder_lift_joint: -1.2, elbow_joint: 1.5, wrist_1_joint: -1.9, wrist_2_joint: -1.57 };
const READY: Record<string, Record<string, number>> = {
  panda: { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, panda_joint7: 0.785 },
  ur3: UR_READY,
  ur5: UR_READY,
  ur10: UR_READY,
  ur3e: UR_READY,
  ur5e: UR_READY,
  romeo: { RShoulderPitch: 0.6, RElbowRoll: 1.2, RElbowYaw: 0.8 },
  // Pepper's and NAO's right hand out in front, clear of their fitted torso shapes along the whole
  // circle (with Romeo's pose their wrist starts inside the torso, and the rows measured the
  // robot's own body in the path, not the solver): with and without the link shapes they track the
  // same, and no self pair comes within the self margin.
  pepper: { RShoulderPitch: 0.2, RShoulderRoll: -0.3, RElbowRoll: 0.6, RElbowYaw: 1.4 },
  nao: { RShoulderPitch: 0.2, RShoulderRoll: -0.3, RElbowRoll: 0.9, RElbowYaw: 1.4 },
};

export type StudioRobot = { id: string; urdf: string; endEffector: string; ready: Record<string, number>; solverShapes: ShapeSpec[] };

async function load(source: { preset: string }) {
  const api = await loadSolverApi();
  return loadRobot(source, { fetchBytes: async (url) => readServedFile(url), inspect: async (urdf) => api.inspectUrdf(urdf) });
}

/** Every installed preset as the studio loads it. */
export async function presetRobots(only: string[] | null): Promise<StudioRobot[]> {
  const out: StudioRobot[] = [];
  for (const { id } of catalog.robots) {
    if (only && !only.includes(id) && !only.some((o) => o.startsWith('studio'))) continue;
    try {
      readServedFile(`/robots/${id}/collision-shapes.json`);
    } catch {
      continue; // not installed
    }
    const robot = await load({ preset: id });
    const known = new Set(robot.info.joints.map((j) => j.name));
    const ready = Object.fromEntries(Object.entries(READY[id] ?? {}).filter(([j]) => known.has(j)));
    out.push({ id, urdf: robot.urdf, endEffector: robot.endEffector, ready, solverShapes: solverLinkShapes(robot.linkShapes) });
  }
  return out;
}

export type ExampleRow = { robot: string; scenario: string; endEffector: string; config: SolverConfig; frames: { time: number; input: SolveInput }[] };

/** A shipped example played as `npm run play` plays it, with every solve input recorded. */
export async function exampleRow(name: 'kiosk' | 'cobot', duration: number): Promise<ExampleRow> {
  const api = await loadSolverApi();
  const parsed = parseProgram(readFileSync(new URL(`public/examples/${name}.brio.json`, root), 'utf8'));
  if (!parsed.ok) throw new Error(`${name}: invalid example`);
  const events = JSON.parse(readFileSync(new URL(`tests/fixtures/${name}.events.json`, root), 'utf8'));
  const robot = await load(parsed.program.robot as { preset: string });
  const configs: SolverConfig[] = [];
  let frames: { time: number; input: SolveInput }[] = [];
  const makeSolver = (config: SolverConfig): Solver => {
    const solver = new api.Solver(config);
    configs.push(config);
    frames = []; // a run starts from a fresh solver: keep the last one's inputs
    const solve = solver.solve.bind(solver);
    solver.solve = (input) => {
      frames.push({ time: input.time, input: structuredClone(input) });
      return solve(input);
    };
    return solver;
  };
  const program = compileForRobot(parsed.program, robot);
  runHeadless({ makeSolver, urdf: robot.urdf, program, programName: name, robotName: robot.name, events, duration });
  return { robot: robot.presetId ?? name, scenario: `example-${name}`, endEffector: robot.endEffector, config: configs[configs.length - 1], frames };
}
