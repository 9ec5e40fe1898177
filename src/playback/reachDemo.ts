// The foundation's one state, "Reach": a Position Match on the hand toward a target circling
// slowly in front of the robot, with Joint Limits and joint-velocity smoothing.
import type { ObjectiveSpec, Vec3 } from '../solver/types';

export const REACH_OBJECTIVE = 'reach';
const CENTER: Vec3 = [0.45, 0, 0.45];
const RADIUS = 0.15;
/** Seconds per revolution. */
const PERIOD = 8;

export function reachObjectives(endEffector: string): ObjectiveSpec[] {
  return [
    { name: REACH_OBJECTIVE, kind: 'PositionMatch', link: endEffector, weight: 50, goal: { type: 'Translation', value: reachTarget(0) } },
    { name: 'joint limits', kind: 'JointLimits', weight: 10 },
    { name: 'smoothness', kind: 'JointVelocityMinimization', weight: 5 },
  ];
}

/** Target position at time `t` seconds: a circle in the robot's Y–Z plane. */
export function reachTarget(t: number): Vec3 {
  const a = (2 * Math.PI * t) / PERIOD;
  return [CENTER[0], CENTER[1] + RADIUS * Math.cos(a), CENTER[2] + RADIUS * Math.sin(a)];
}
