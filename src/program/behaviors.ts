// The Behavior Property catalog: every objective kind the solver knows, grouped in the paper's six
// categories, with what the editor needs to show and edit it. Pure data, no React.
import type { Goal, GoalType, ObjectiveKind, ObjectiveKindName, Transform } from '../solver/types';
import { OBJECTIVE_GOAL_TYPES } from '../solver/types';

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

export type BehaviorInfo = {
  kind: ObjectiveKindName;
  category: Category;
  label: string;
  description: string;
  params: BehaviorParam[];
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

function b(kind: ObjectiveKindName, category: Category, label: string, description: string, params: BehaviorParam[] = [], extension = false): BehaviorInfo {
  return { kind, category, label, description, params, goalType: OBJECTIVE_GOAL_TYPES[kind], ...(extension ? { extension } : {}) };
}

export const BEHAVIORS: Record<ObjectiveKindName, BehaviorInfo> = {
  CollisionAvoidance: b('CollisionAvoidance', 'Basic', 'Collision Avoidance', 'Keeps links away from each other and from obstacles'),
  JointLimits: b('JointLimits', 'Basic', 'Joint Limits', 'Penalises joints near the ends of their range'),
  JointVelocityMinimization: b('JointVelocityMinimization', 'Basic', 'Joint Velocity Minimization', 'Discourages fast joint motion'),
  JointAccelerationMinimization: b('JointAccelerationMinimization', 'Basic', 'Joint Acceleration Minimization', 'Discourages sudden changes of joint speed'),
  JointJerkMinimization: b('JointJerkMinimization', 'Basic', 'Joint Jerk Minimization', 'Discourages jerky joint motion'),
  OriginVelocityMinimization: b('OriginVelocityMinimization', 'Basic', 'Origin Velocity Minimization', 'Discourages fast motion of the robot base'),
  OriginAccelerationMinimization: b('OriginAccelerationMinimization', 'Basic', 'Origin Acceleration Minimization', 'Discourages sudden changes of base speed'),
  OriginJerkMinimization: b('OriginJerkMinimization', 'Basic', 'Origin Jerk Minimization', 'Discourages jerky base motion'),
  SmoothnessMacro: b('SmoothnessMacro', 'Basic', 'Smoothness Macro', 'Velocity, acceleration and jerk of joints, base and links together', parts),
  PositionBounding: b('PositionBounding', 'Bounding', 'Position Bounding', 'Keeps a link inside an ellipsoid', [link]),
  OrientationBounding: b('OrientationBounding', 'Bounding', 'Orientation Bounding', 'Keeps a link within an angle of an orientation', [link]),
  JointBounding: b('JointBounding', 'Bounding', 'Joint Bounding', 'Keeps a joint within a range around a value', [joint]),
  PositionMatch: b('PositionMatch', 'Matching', 'Position Match', 'Moves a link to a position', [link]),
  OrientationMatch: b('OrientationMatch', 'Matching', 'Orientation Match', 'Turns a link to an orientation', [link]),
  JointMatch: b('JointMatch', 'Matching', 'Joint Match', 'Drives a joint to a value', [joint]),
  DistanceMatch: b('DistanceMatch', 'Matching', 'Distance Match', 'Holds two links at a distance', linkPair),
  PositionMirroring: b('PositionMirroring', 'Mirroring', 'Position Mirroring', 'Makes one link follow another at an offset', linkPair),
  OrientationMirroring: b('OrientationMirroring', 'Mirroring', 'Orientation Mirroring', 'Makes one link turn like another, with an offset', linkPair),
  JointMirroring: b('JointMirroring', 'Mirroring', 'Joint Mirroring', 'Makes one joint follow another, with an offset', jointPair),
  PositionLiveliness: b('PositionLiveliness', 'Liveliness', 'Position Liveliness', 'Adds smooth wandering to a link position', [link, frequency]),
  OrientationLiveliness: b('OrientationLiveliness', 'Liveliness', 'Orientation Liveliness', 'Adds smooth wandering to a link orientation', [link, frequency]),
  JointLiveliness: b('JointLiveliness', 'Liveliness', 'Joint Liveliness', 'Adds smooth wandering to one joint', [joint, frequency]),
  RelativeMotionLiveliness: b('RelativeMotionLiveliness', 'Liveliness', 'Relative Motion Liveliness', 'Varies the distance between two links smoothly', [...linkPair, frequency]),
  Gravity: b('Gravity', 'Force', 'Gravity', 'Pulls a link downwards as if it were heavy', [link]),
  CenterOfMass: b('CenterOfMass', 'Force', 'Center of Mass', 'Moves the robot’s centre of mass to a point (Extend-level example)', [], true),
};

export const BEHAVIOR_LIST: BehaviorInfo[] = Object.values(BEHAVIORS);

export function behaviorsIn(category: Category): BehaviorInfo[] {
  return BEHAVIOR_LIST.filter((x) => x.category === category);
}

const IDENTITY: [number, number, number, number] = [0, 0, 0, 1];

/** Where the robot is now: the pose of the property's link and the value of its joint, when known. */
export type CurrentPose = { link?: Transform | null; joint?: number | null };

/**
 * A goal to start from. Goals that name a place or a value the robot already has (Position and
 * Orientation Match and Bounding, Joint Match and Bounding) start where the link or joint is now,
 * so a new property costs ~0 before any edit; otherwise zero offsets, small amplitudes, a pose in
 * front of the robot.
 */
export function defaultGoal(kind: ObjectiveKindName, now: CurrentPose = {}): Goal | undefined {
  const at = now.link ?? null;
  const value = now.joint ?? 0;
  switch (BEHAVIORS[kind].goalType) {
    case null:
      return undefined;
    case 'Translation':
      if (kind === 'PositionMirroring') return { type: 'Translation', value: [0, 0, 0] };
      return { type: 'Translation', value: at ? [...at.translation] : [0.4, 0, 0.5] };
    case 'Rotation':
      return { type: 'Rotation', value: kind === 'OrientationMatch' && at ? [...at.rotation] : IDENTITY };
    case 'Scalar':
      if (kind === 'DistanceMatch') return { type: 'Scalar', value: 0.2 };
      if (kind === 'JointLiveliness' || kind === 'RelativeMotionLiveliness') return { type: 'Scalar', value: 0.1 };
      return { type: 'Scalar', value: kind === 'JointMatch' ? value : 0 };
    case 'Size':
      return { type: 'Size', value: kind === 'OrientationLiveliness' ? [0.1, 0.1, 0.1] : [0.03, 0.03, 0.03] };
    case 'Ellipse':
      return { type: 'Ellipse', translation: at ? [...at.translation] : [0.4, 0, 0.5], rotation: IDENTITY, size: [0.2, 0.2, 0.2] };
    case 'RotationRange':
      return { type: 'RotationRange', rotation: at ? [...at.rotation] : IDENTITY, delta: 0.5 };
    case 'ScalarRange':
      return { type: 'ScalarRange', value, delta: 0.5 };
  }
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
    link: tip, link1: first, link2: tip,
    joint: names.joints[0] ?? '', joint1: names.joints[0] ?? '', joint2: names.joints[1] ?? names.joints[0] ?? '',
    frequency: 0.5, joints: true, origin: true, links: true,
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
