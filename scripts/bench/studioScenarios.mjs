// The rows in the studio's configuration (see studio.ts): one `studio-collision` and one
// `studio-nohulls` row per installed preset, and the two shipped examples. Filter with
// `--only studio`, `--only romeo`, `--only example-kiosk`, ….
import { runnerImport } from 'vite';
import { boxesNearPath } from './boxes.mjs';
import { circleFrames, coreObjectives, endEffectorPose } from './scenarios.mjs';

const BOXES = 20;
const EXAMPLES = [
  ['kiosk', 3.5],
  ['cobot', 4],
];

const wanted = (only, ...names) => !only || names.some((n) => only.includes(n) || only.some((o) => n.startsWith(o)));

export async function studioScenarios(wasm, only) {
  const { module } = await runnerImport(new URL('./studio.ts', import.meta.url).pathname, { configFile: false, logLevel: 'error' });
  const rows = [];
  for (const robot of await module.presetRobots(only)) {
    if (!wanted(only, robot.id, 'studio-collision', 'studio-nohulls')) continue;
    const pose = endEffectorPose(wasm, robot.urdf, robot.endEffector, robot.ready);
    const objectives = coreObjectives(robot.endEffector);
    objectives[1].goal = { type: 'Rotation', value: pose.rotation };
    const config = { urdf: robot.urdf, objectives, initialJoints: robot.ready, shapes: [], options: {} };
    const frames = circleFrames(pose.translation);
    const boxes = boxesNearPath(wasm, config, frames, pose.translation, BOXES, robot.solverShapes);
    const avoid = [...objectives, { name: 'avoid', weight: 20, kind: 'CollisionAvoidance' }];
    const row = (scenario, shapes, extra) => ({
      robot: robot.id,
      scenario,
      endEffector: robot.endEffector,
      config: { ...config, objectives: avoid, shapes },
      frames,
      ...extra,
    });
    // lively_runner.py gives lively-tk world boxes only: it runs where the robot has no fitted link shapes.
    rows.push(row('studio-collision', [...robot.solverShapes, ...boxes], robot.solverShapes.length ? { lively: false } : {}));
    rows.push(row('studio-nohulls', boxes, { lively: false }));
  }
  for (const [name, duration] of EXAMPLES) {
    if (wanted(only, `example-${name}`)) rows.push({ ...(await module.exampleRow(name, duration)), lively: false });
  }
  return rows;
}
