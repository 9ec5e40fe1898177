// The Behavior Property catalog: every objective kind the solver knows, grouped in the paper's six
// categories, with what the editor needs to show and edit it. Pure data, no React.
import type { Goal, GoalType, ObjectiveKind, ObjectiveKindName, Quat, Transform, Vec3 } from '../solver/types';

export const CATEGORIES = ['Basic', 'Bounding', 'Matching', 'Mirroring', 'Liveliness', 'Force'] as const;
export type Category = (typeof CATEGORIES)[number];

/** Colour (accessible on the dark UI) and a one-glyph icon per category. */
export const CATEGORY_STYLE: Record<Category, { color: string; icon: string; description: string }> = {
  Basic: { color: '#8aa4c8', icon: '◆', description: 'Always-useful terms: limits, smoothness, collisions' },
  Bounding: { color: '#e0a050', icon: '▢', description: 'Keep a link or joint inside a region' },
  Matching: { color: '#5fb8a0', icon: '◎', description: 'Drive a link or joint to a goal' },
  Mirroring: { color: '#b08ae0', icon: '⇋', description: 'Make one part follow another' },
  Liveliness: { color: '#e07a9a', icon: '∿', description: 'Smooth noise that makes motion feel alive' },
  Force: { color: '#c8c060', icon: '↓', description: 'Physical effects such as gravity' },
};

/** One parameter of an objective kind, as the inspector edits it. */
export type BehaviorParam =
  | { key: 'link' | 'link1' | 'link2'; type: 'link'; label: string }
  | { key: 'joint' | 'joint1' | 'joint2'; type: 'joint'; label: string }
  | { key: 'frequency'; type: 'frequency'; label: string }
  | { key: 'joints' | 'origin' | 'links'; type: 'flag'; label: string };

/** Where the robot is now: the pose of the property's link and the value of its joint, when known. */
export type CurrentPose = { link?: Transform | null; joint?: number | null };

type GoalOf<T extends GoalType> = Extract<Goal, { type: T }>;

/** The simulator handles that edit a goal in 3D, by the goal types each can edit. */
type GizmoFor = {
  Translation: 'point';
  Rotation: 'rotation';
  RotationRange: 'rotation';
  Ellipse: 'ellipse';
  Scalar: 'jointArc';
  ScalarRange: 'jointArc';
  Size: never;
};
export type GizmoKind = GizmoFor[GoalType];

/** The unit of a goal's Scalar, ScalarRange or Size numbers; `joint`: the unit of the property's joint. */
export type GoalUnit = 'metres' | 'degrees' | 'joint';

/**
 * What a behaviour's goal is: its type; `start`, the goal a new property starts from; the unit of
 * its numbers (metres when absent); and the handle that edits it in the simulator (none when the
 * goal is not a place: an offset, an amplitude, a distance).
 */
export type GoalInfo = { [T in GoalType]: { type: T; start: (now: CurrentPose) => GoalOf<T>; unit?: GoalUnit; gizmo?: GizmoFor[T] } }[GoalType];

/** Everything the editor knows of one behaviour: the picker, the inspector and the gizmos read it here. */
export type BehaviorInfo = {
  kind: ObjectiveKindName;
  category: Category;
  label: string;
  description: string;
  params: BehaviorParam[];
  /** The goal it takes, or null. */
  goal: GoalInfo | null;
  /** `goal.type`, or null. */
  goalType: GoalType | null;
  /** Not one of the paper's 24 (the Extend-level worked example). */
  extension?: boolean;
};

const link: BehaviorParam = { key: 'link', type: 'link', label: 'Link' };
const linkPair: BehaviorParam[] = [
  { key: 'link1', type: 'link', label: 'First link' },
  { key: 'link2', type: 'link', label: 'Second link' },
];
const joint: BehaviorParam = { key: 'joint', type: 'joint', label: 'Joint' };
const jointPair: BehaviorParam[] = [
  { key: 'joint1', type: 'joint', label: 'First joint' },
  { key: 'joint2', type: 'joint', label: 'Second joint' },
];
const frequency: BehaviorParam = { key: 'frequency', type: 'frequency', label: 'Frequency' };
const parts: BehaviorParam[] = [
  { key: 'joints', type: 'flag', label: 'Joints' },
  { key: 'origin', type: 'flag', label: 'Origin' },
  { key: 'links', type: 'flag', label: 'Links' },
];

// Goals that name a place or a value the robot already has start where the link or joint is now,
// so a new property costs ~0 before any edit; otherwise zero offsets, small amplitudes, a pose in
// front of the robot.
const IN_FRONT: Vec3 = [0.4, 0, 0.5];
const identity = (): Quat => [0, 0, 0, 1];
const linkPosition = (now: CurrentPose): Vec3 => (now.link ? [...now.link.translation] : [...IN_FRONT]);
const linkRotation = (now: CurrentPose): Quat => (now.link ? [...now.link.rotation] : identity());
const jointValue = (now: CurrentPose): number => now.joint ?? 0;
const scalar = (value: number, unit: GoalUnit): GoalInfo => ({ type: 'Scalar', start: () => ({ type: 'Scalar', value }), unit });
const size = (amplitude: number, unit: GoalUnit): GoalInfo => ({
  type: 'Size',
  start: () => ({ type: 'Size', value: [amplitude, amplitude, amplitude] }),
  unit,
});
const pointAtLink: GoalInfo = { type: 'Translation', start: (now) => ({ type: 'Translation', value: linkPosition(now) }), gizmo: 'point' };

/** A catalog entry as written below (no parameters and no goal when left out). */
type Entry = Omit<BehaviorInfo, 'kind' | 'goalType' | 'goal' | 'params'> & { params?: BehaviorParam[]; goal?: GoalInfo };

const ENTRIES: Record<ObjectiveKindName, Entry> = {
  CollisionAvoidance: { category: 'Basic', label: 'Collision Avoidance', description: 'Keeps links away from each other and from obstacles' },
  JointLimits: { category: 'Basic', label: 'Joint Limits', description: 'Penalises joints near the ends of their range' },
  JointVelocityMinimization: { category: 'Basic', label: 'Joint Velocity Minimization', description: 'Discourages fast joint motion' },
  JointAccelerationMinimization: { category: 'Basic', label: 'Joint Acceleration Minimization', description: 'Discourages sudden changes of joint speed' },
  JointJerkMinimization: { category: 'Basic', label: 'Joint Jerk Minimization', description: 'Discourages jerky joint motion' },
  OriginVelocityMinimization: { category: 'Basic', label: 'Origin Velocity Minimization', description: 'Discourages fast motion of the robot base' },
  OriginAccelerationMinimization: { category: 'Basic', label: 'Origin Acceleration Minimization', description: 'Discourages sudden changes of base speed' },
  OriginJerkMinimization: { category: 'Basic', label: 'Origin Jerk Minimization', description: 'Discourages jerky base motion' },
  SmoothnessMacro: {
    category: 'Basic',
    label: 'Smoothness Macro',
    description: 'Velocity, acceleration and jerk of joints, base and links together',
    params: parts,
  },
  PositionBounding: {
    category: 'Bounding',
    label: 'Position Bounding',
    description: 'Keeps a link inside an ellipsoid',
    params: [link],
    goal: {
      type: 'Ellipse',
      start: (now) => ({ type: 'Ellipse', translation: linkPosition(now), rotation: identity(), size: [0.2, 0.2, 0.2] }),
      gizmo: 'ellipse',
    },
  },
  OrientationBounding: {
    category: 'Bounding',
    label: 'Orientation Bounding',
    description: 'Keeps a link within an angle of an orientation',
    params: [link],
    goal: { type: 'RotationRange', start: (now) => ({ type: 'RotationRange', rotation: linkRotation(now), delta: 0.5 }), gizmo: 'rotation' },
  },
  JointBounding: {
    category: 'Bounding',
    label: 'Joint Bounding',
    description: 'Keeps a joint within a range around a value',
    params: [joint],
    goal: { type: 'ScalarRange', start: (now) => ({ type: 'ScalarRange', value: jointValue(now), delta: 0.5 }), unit: 'joint', gizmo: 'jointArc' },
  },
  PositionMatch: { category: 'Matching', label: 'Position Match', description: 'Moves a link to a position', params: [link], goal: pointAtLink },
  OrientationMatch: {
    category: 'Matching',
    label: 'Orientation Match',
    description: 'Turns a link to an orientation',
    params: [link],
    goal: { type: 'Rotation', start: (now) => ({ type: 'Rotation', value: linkRotation(now) }), gizmo: 'rotation' },
  },
  JointMatch: {
    category: 'Matching',
    label: 'Joint Match',
    description: 'Drives a joint to a value',
    params: [joint],
    goal: { type: 'Scalar', start: (now) => ({ type: 'Scalar', value: jointValue(now) }), unit: 'joint', gizmo: 'jointArc' },
  },
  DistanceMatch: { category: 'Matching', label: 'Distance Match', description: 'Holds two links at a distance', params: linkPair, goal: scalar(0.2, 'metres') },
  PositionMirroring: {
    category: 'Mirroring',
    label: 'Position Mirroring',
    description: 'Makes one link follow another at an offset',
    params: linkPair,
    goal: { type: 'Translation', start: () => ({ type: 'Translation', value: [0, 0, 0] }) },
  },
  OrientationMirroring: {
    category: 'Mirroring',
    label: 'Orientation Mirroring',
    description: 'Makes one link turn like another, with an offset',
    params: linkPair,
    goal: { type: 'Rotation', start: () => ({ type: 'Rotation', value: identity() }) },
  },
  JointMirroring: {
    category: 'Mirroring',
    label: 'Joint Mirroring',
    description: 'Makes one joint follow another, with an offset',
    params: jointPair,
    goal: scalar(0, 'joint'),
  },
  PositionLiveliness: {
    category: 'Liveliness',
    label: 'Position Liveliness',
    description: 'Adds smooth wandering to a link position',
    params: [link, frequency],
    goal: size(0.03, 'metres'),
  },
  OrientationLiveliness: {
    category: 'Liveliness',
    label: 'Orientation Liveliness',
    description: 'Adds smooth wandering to a link orientation',
    params: [link, frequency],
    goal: size(0.1, 'degrees'),
  },
  JointLiveliness: {
    category: 'Liveliness',
    label: 'Joint Liveliness',
    description: 'Adds smooth wandering to one joint',
    params: [joint, frequency],
    goal: scalar(0.1, 'joint'),
  },
  RelativeMotionLiveliness: {
    category: 'Liveliness',
    label: 'Relative Motion Liveliness',
    description: 'Varies the distance between two links smoothly',
    params: [...linkPair, frequency],
    goal: scalar(0.1, 'metres'),
  },
  Gravity: { category: 'Force', label: 'Gravity', description: 'Pulls a link downwards as if it were heavy', params: [link] },
  CenterOfMass: {
    category: 'Force',
    label: 'Center of Mass',
    description: 'Moves the robot’s centre of mass to a point (Extend-level example)',
    goal: pointAtLink,
    extension: true,
  },
};

/** The catalog: one record per objective kind the solver builds (`tests/catalog.test.ts` checks both ways against the real wasm). */
export const BEHAVIORS = Object.fromEntries(
  (Object.keys(ENTRIES) as ObjectiveKindName[]).map((kind): [ObjectiveKindName, BehaviorInfo] => {
    const { params = [], goal = null, ...rest } = ENTRIES[kind];
    return [kind, { ...rest, kind, params, goal, goalType: goal?.type ?? null }];
  }),
) as Record<ObjectiveKindName, BehaviorInfo>;

export const BEHAVIOR_LIST: BehaviorInfo[] = Object.values(BEHAVIORS);

export function behaviorsIn(category: Category): BehaviorInfo[] {
  return BEHAVIOR_LIST.filter((x) => x.category === category);
}

/** The goal a new property of `kind` starts from (see `GoalInfo.start`); undefined if it takes none. */
export function defaultGoal(kind: ObjectiveKindName, now: CurrentPose = {}): Goal | undefined {
  return BEHAVIORS[kind].goal?.start(now);
}

/** What a new property is filled from: the robot's names, its end effector and, when solved, its pose. */
export type RobotNames = {
  links: string[];
  joints: string[];
  /** The link a single-link property targets (the catalog's end effector; else the last link). */
  endEffector?: string;
  poseOf?: (link: string) => Transform | null;
  jointValue?: (joint: string) => number | null;
};

/**
 * A fresh ObjectiveKind for `kind`, its parameters filled from the robot's names (the end effector
 * for a single link, the first link and the end effector for a pair; the first actuated joints),
 * frequency 0.5 Hz, all parts on.
 */
export function defaultBehavior(kind: ObjectiveKindName, names: RobotNames = { links: [], joints: [] }): ObjectiveKind {
  const out: Record<string, unknown> = { kind };
  const first = names.links[0] ?? '';
  const tip = names.endEffector && names.links.includes(names.endEffector) ? names.endEffector : (names.links[names.links.length - 1] ?? '');
  const pick: Record<BehaviorParam['key'], unknown> = {
    link: tip,
    link1: first,
    link2: tip,
    joint: names.joints[0] ?? '',
    joint1: names.joints[0] ?? '',
    joint2: names.joints[1] ?? names.joints[0] ?? '',
    frequency: 0.5,
    joints: true,
    origin: true,
    links: true,
  };
  for (const p of BEHAVIORS[kind].params) out[p.key] = pick[p.key];
  return out as ObjectiveKind;
}

/** A new property's behaviour and goal: the goal starts at the current pose of the chosen link or joint. */
export function newBehavior(kind: ObjectiveKindName, names: RobotNames = { links: [], joints: [] }): { behavior: ObjectiveKind; goal: Goal | undefined } {
  const behavior = defaultBehavior(kind, names);
  const params = behavior as unknown as Record<string, unknown>;
  const link = typeof params.link === 'string' ? names.poseOf?.(params.link) : null;
  const joint = typeof params.joint === 'string' ? names.jointValue?.(params.joint) : null;
  return { behavior, goal: defaultGoal(kind, { link, joint }) };
}
