// Which unit a property's scalar and size goals are in, from its behaviour and the robot's joints.
import type { ObjectiveKind, RobotInfo } from '../solver/types';
import { DEGREES, METRES, type Unit } from './GoalEditor';

function jointUnit(name: string | undefined, robot: RobotInfo | null): Unit {
  const joint = robot?.joints.find((j) => j.name === name);
  return joint?.kind === 'prismatic' ? METRES : DEGREES;
}

export function goalUnits(behavior: ObjectiveKind, robot: RobotInfo | null): { scalar: Unit; size: Unit } {
  const b = behavior as ObjectiveKind & { joint?: string; joint1?: string };
  const scalar = b.joint !== undefined || b.joint1 !== undefined ? jointUnit(b.joint ?? b.joint1, robot) : METRES;
  const size = behavior.kind === 'OrientationLiveliness' ? DEGREES : METRES;
  return { scalar, size };
}
