// How a property's Scalar, ScalarRange and Size goal numbers are shown: the unit its catalog
// record names, a `joint` unit resolved against the robot (metres if prismatic, else degrees).
import { BEHAVIORS } from '../program/behaviors';
import type { ObjectiveKind, RobotInfo } from '../solver/types';
import { DEGREES, METRES, type Unit } from './GoalEditor';

function jointUnit(name: string | undefined, robot: RobotInfo | null): Unit {
  const joint = robot?.joints.find((j) => j.name === name);
  return joint?.kind === 'prismatic' ? METRES : DEGREES;
}

export function goalUnit(behavior: ObjectiveKind, robot: RobotInfo | null): Unit {
  const unit = BEHAVIORS[behavior.kind].goal?.unit ?? 'metres';
  if (unit === 'joint') {
    const b = behavior as ObjectiveKind & { joint?: string; joint1?: string };
    return jointUnit(b.joint ?? b.joint1, robot);
  }
  return unit === 'degrees' ? DEGREES : METRES;
}
