// The goal of the selected property, in 3D, editable: the handle its catalog record names (a
// point, an orientation, a bounding ellipsoid or an arc on a joint). Properties whose goal is not a
// place (amplitudes, offsets) have none.
import { BEHAVIORS } from '../program/behaviors';
import { findItem } from '../program/itemEdits';
import type { PropertyItem } from '../program/types';
import type { Goal, ObjectiveKind, RobotInfo } from '../solver/types';
import { useProgramStore } from '../store/programStore';
import { useRobotStore } from '../store/robotStore';
import { useSelectionStore } from '../store/selectionStore';
import { EllipseGoal } from './EllipseGoal';
import { jointAxes } from './jointAxis';
import { JointArc } from './JointArc';
import { PointGoal } from './PointGoal';
import { RotationGoal } from './RotationGoal';

type Named = ObjectiveKind & { link?: string; joint?: string };

export function GoalGizmos() {
  const selection = useSelectionStore((s) => s.selection);
  const program = useProgramStore((s) => s.program);
  const info = useRobotStore((s) => s.info);
  const urdf = useRobotStore((s) => s.urdf);
  if (selection?.kind !== 'item') return null;
  const found = findItem(program, selection.itemId);
  if (!found || found.item.type !== 'property') return null;
  const p: PropertyItem = found.item;
  const goal = p.goal;
  if (!goal) return null;
  const { link, joint } = p.behavior as Named;
  switch (BEHAVIORS[p.behavior.kind].goal?.gizmo) {
    case 'point':
      return goal.type === 'Translation' ? <PointGoal propertyId={p.id} value={goal.value} /> : null;
    case 'rotation':
      if (link === undefined) return null;
      if (goal.type === 'Rotation') return <RotationGoal propertyId={p.id} link={link} rotation={goal.value} />;
      return goal.type === 'RotationRange' ? <RotationGoal propertyId={p.id} link={link} rotation={goal.rotation} delta={goal.delta} /> : null;
    case 'ellipse':
      return goal.type === 'Ellipse' ? <EllipseGoal propertyId={p.id} goal={goal} /> : null;
    case 'jointArc':
      return joint !== undefined && info && urdf ? jointArc(p.id, joint, goal, info, urdf) : null;
    default:
      return null;
  }
}

/** An arc on a revolute joint's axis (a prismatic joint has no arc). */
function jointArc(propertyId: string, joint: string, goal: Goal, info: RobotInfo, urdf: string) {
  const found = info.joints.find((j) => j.name === joint);
  const axis = jointAxes(urdf).get(joint);
  if (!found || !axis || found.kind === 'prismatic') return null;
  if (goal.type === 'Scalar') return <JointArc propertyId={propertyId} joint={found} axis={axis} value={goal.value} />;
  if (goal.type === 'ScalarRange') return <JointArc propertyId={propertyId} joint={found} axis={axis} value={goal.value} delta={goal.delta} />;
  return null;
}
