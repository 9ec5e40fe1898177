// The benchmark scenarios: one robot, objectives, environment boxes and a 60 Hz target on a 5 cm
// circle, in the solver's own config format (the lively runner translates it).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { boxesNearPath } from './boxes.mjs';

const root = fileURLToPath(new URL('../../', import.meta.url));

export const FRAMES = 360; // 6 s at 60 Hz
export const WARMUP = 60; // frames to reach the circle before errors count

export const ROBOTS = {
  ur5: {
    urdf: 'robots/ur5/urdf/ur5_robot.urdf',
    ee: 'tool0',
    ready: { shoulder_lift_joint: -1.2, elbow_joint: 1.5, wrist_1_joint: -1.9, wrist_2_joint: -1.57 },
    livelyJoints: ['shoulder_pan_joint', 'wrist_3_joint'],
  },
  panda: {
    urdf: 'robots/panda/urdf/panda.urdf',
    ee: 'panda_hand',
    ready: { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, panda_joint7: 0.785 },
    livelyJoints: ['panda_joint1', 'panda_joint7'],
  },
  panda_collision: {
    urdf: 'robots/panda/urdf/panda_collision.urdf',
    ee: 'panda_hand',
    ready: { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, panda_joint7: 0.785 },
    livelyJoints: ['panda_joint1', 'panda_joint7'],
  },
  romeo: {
    urdf: 'robots/romeo/urdf/romeo.urdf',
    ee: 'r_wrist',
    ready: { RShoulderPitch: 0.6, RElbowRoll: 1.2, RElbowYaw: 0.8 },
    livelyJoints: ['HeadYaw', 'LShoulderPitch'],
  },
};

export const coreObjectives = (ee) => [
  { name: 'position', weight: 50, kind: 'PositionMatch', link: ee },
  { name: 'orientation', weight: 30, kind: 'OrientationMatch', link: ee },
  { name: 'smooth', weight: 10, kind: 'SmoothnessMacro', joints: true, origin: false, links: true },
  { name: 'limits', weight: 10, kind: 'JointLimits' },
];

export function endEffectorPose(wasm, urdf, ee, joints) {
  const s = new wasm.Solver({ urdf, objectives: [], initialJoints: joints });
  const state = s.solve({ time: 0 });
  s.free?.();
  return state.frames.find((f) => f.link === ee).world;
}

function circle(center, t) {
  const a = 2 * Math.PI * 0.5 * t; // one turn every 2 s
  return [center[0], center[1] + 0.05 * Math.cos(a), center[2] + 0.05 * Math.sin(a)];
}

/** FRAMES frames at 60 Hz with their target on the circle around `center`. */
export const circleFrames = (center) => Array.from({ length: FRAMES }, (_, i) => ({ time: i / 60, target: circle(center, i / 60) }));

/** Every row of the benchmark table. */
export function buildScenarios(wasm, only) {
  const rows = [];
  const add = (robotId, scenario, extra) => {
    if (only && !only.includes(robotId) && !only.includes(scenario)) return;
    const robot = ROBOTS[robotId];
    const urdf = readFileSync(root + robot.urdf, 'utf8');
    const pose = endEffectorPose(wasm, urdf, robot.ee, robot.ready);
    const center = pose.translation;
    const objectives = coreObjectives(robot.ee);
    objectives[1].goal = { type: 'Rotation', value: pose.rotation };
    const config = { urdf, objectives, initialJoints: robot.ready, shapes: [], options: {} };
    const frames = circleFrames(center);
    extra?.(config, robot, center, frames);
    // `arm`: the rows that also get a Python row (brio and lively-tk from Python).
    rows.push({ robot: robotId, scenario, endEffector: robot.ee, config, frames, arm: robotId !== 'romeo' });
  };
  for (const id of ['ur5', 'panda', 'romeo']) add(id, 'core');
  for (const n of [20, 60]) {
    add('panda_collision', `collision-${n}`, (config, robot, center, frames) => {
      config.shapes = boxesNearPath(wasm, config, frames, center, n);
      config.objectives.push({ name: 'avoid', weight: 20, kind: 'CollisionAvoidance' });
    });
  }
  for (const id of ['ur5', 'panda']) {
    add(id, 'lively', (config, robot) => {
      config.objectives.push({
        name: 'wander',
        weight: 10,
        kind: 'PositionLiveliness',
        link: robot.ee,
        frequency: 1,
        goal: { type: 'Size', value: [0.02, 0.02, 0.02] },
      });
      robot.livelyJoints.forEach((joint, i) =>
        config.objectives.push({ name: `sway${i}`, weight: 10, kind: 'JointLiveliness', joint, frequency: 0.5, goal: { type: 'Scalar', value: 0.1 } }),
      );
    });
  }
  return rows;
}
