// Keyframing ("Use current pose", as in the paper's Cobot example): the robot's current solved pose
// becomes goals of a state, in one edit. A state that already matches the joint or link keeps its
// properties and takes the new goals; what is missing is added in one high-priority group.
import type { Goal, ObjectiveKind, Transform } from '../solver/types';
import { BEHAVIORS } from './behaviors';
import { newId } from './ids';
import type { EditResult } from './stateEdits';
import type { GroupItem, Program, PropertyItem, StateItem } from './types';

/** One goal to set: a property of this kind on this link or joint gets `goal`. */
type Target = { behavior: ObjectiveKind; goal: Goal; name: string };

const param = (b: ObjectiveKind, key: 'link' | 'joint') => (b as unknown as Record<string, unknown>)[key];
const sameTarget = (a: ObjectiveKind, b: ObjectiveKind) =>
  a.kind === b.kind && param(a, 'link') === param(b, 'link') && param(a, 'joint') === param(b, 'joint');

function withGoals(items: StateItem[], targets: Target[], group: { name: string }): StateItem[] {
  const unmet = new Set(targets);
  const set = (p: PropertyItem): PropertyItem => {
    const t = targets.find((x) => unmet.has(x) && sameTarget(x.behavior, p.behavior));
    if (!t) return p;
    unmet.delete(t);
    return { ...p, goal: t.goal };
  };
  const updated = items.map((i) => (i.type === 'property' ? set(i) : { ...i, items: i.items.map(set) }));
  if (unmet.size === 0) return updated;
  const added: PropertyItem[] = [...unmet].map((t) => ({ type: 'property', id: newId('prop'), name: t.name, behavior: t.behavior, goal: t.goal }));
  const fresh: GroupItem = { type: 'group', id: newId('group'), name: group.name, priority: 'high', items: added };
  return [fresh, ...updated];
}

function captureInto(program: Program, stateId: string, targets: Target[], groupName: string): EditResult {
  const state = program.states.find((s) => s.id === stateId);
  if (!state) return { refused: 'That state no longer exists.' };
  if (state.kind !== 'state') return { refused: `${state.name} holds no properties: capture the pose into a state.` };
  if (targets.length === 0) return { refused: 'There is no solved pose to capture yet.' };
  return { ...program, states: program.states.map((s) => (s.id === stateId ? { ...s, items: withGoals(s.items, targets, { name: groupName }) } : s)) };
}

/** A Joint Match for every given (actuated) joint at its current value. */
export function captureJointPose(program: Program, stateId: string, joints: { name: string; value: number }[]): EditResult {
  const targets = joints.map<Target>((j) => ({
    behavior: { kind: 'JointMatch', joint: j.name },
    goal: { type: 'Scalar', value: j.value },
    name: `${BEHAVIORS.JointMatch.label} ${j.name}`,
  }));
  return captureInto(program, stateId, targets, 'Captured joint pose');
}

/** A Position Match and an Orientation Match of `link` at its current world pose. */
export function captureLinkPose(program: Program, stateId: string, link: string, pose: Transform | null): EditResult {
  if (!link) return { refused: 'Pick the link whose pose to capture.' };
  const targets: Target[] = pose
    ? [
        { behavior: { kind: 'PositionMatch', link }, goal: { type: 'Translation', value: [...pose.translation] }, name: `${link} position` },
        { behavior: { kind: 'OrientationMatch', link }, goal: { type: 'Rotation', value: [...pose.rotation] }, name: `${link} orientation` },
      ]
    : [];
  return captureInto(program, stateId, targets, `${link} pose`);
}
