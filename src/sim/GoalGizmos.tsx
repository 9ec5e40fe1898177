// The goal of the selected property, in 3D, editable: a point, an orientation, a bounding
// ellipsoid or an arc on a joint. Properties whose goal is not a place (amplitudes, offsets) show none.
import { findItem } from '../program/itemEdits';
import type { PropertyItem } from '../program/types';
import { useProgramStore } from '../store/programStore';
import { useRobotStore } from '../store/robotStore';
import { useSelectionStore } from '../store/selectionStore';
import { EllipseGoal } from './EllipseGoal';
import { jointAxes } from './jointAxis';
import { JointArc } from './JointArc';
import { PointGoal } from './PointGoal';
import { RotationGoal } from './RotationGoal';

export function GoalGizmos() {
  const selection = useSelectionStore((s) => s.selection);
  const program = useProgramStore((s) => s.program);
  const info = useRobotStore((s) => s.info);
  const urdf = useRobotStore((s) => s.urdf);
  if (selection?.kind !== 'item') return null;
  const found = findItem(program, selection.itemId);
  if (!found || found.item.type !== 'property' || !found.item.goal) return null;
  const p: PropertyItem = found.item;
  const goal = p.goal!;
  const b = p.behavior;
  if ((b.kind === 'PositionMatch' || b.kind === 'CenterOfMass') && goal.type === 'Translation') return <PointGoal propertyId={p.id} value={goal.value} />;
  if (b.kind === 'OrientationMatch' && goal.type === 'Rotation') return <RotationGoal propertyId={p.id} link={b.link} rotation={goal.value} />;
  if (b.kind === 'OrientationBounding' && goal.type === 'RotationRange') return <RotationGoal propertyId={p.id} link={b.link} rotation={goal.rotation} delta={goal.delta} />;
  if (b.kind === 'PositionBounding' && goal.type === 'Ellipse') return <EllipseGoal propertyId={p.id} goal={goal} />;
  if ((b.kind === 'JointMatch' || b.kind === 'JointBounding') && info && urdf) {
    const joint = info.joints.find((j) => j.name === b.joint);
    const axis = jointAxes(urdf).get(b.joint);
    if (!joint || !axis || joint.kind === 'prismatic') return null;
    if (goal.type === 'Scalar') return <JointArc propertyId={p.id} joint={joint} axis={axis} value={goal.value} />;
    if (goal.type === 'ScalarRange') return <JointArc propertyId={p.id} joint={joint} axis={axis} value={goal.value} delta={goal.delta} />;
  }
  return null;
}
