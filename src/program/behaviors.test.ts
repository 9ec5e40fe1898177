import { describe, expect, it } from 'vitest';
import { BEHAVIOR_LIST, BEHAVIORS, CATEGORIES, behaviorsIn, defaultBehavior, defaultGoal, newBehavior } from './behaviors';
import { behaviorSchema, goalSchema } from './schema';

describe('behavior catalog', () => {
  it('holds the paper’s 24 properties in six categories, plus the Extend example', () => {
    expect(CATEGORIES).toHaveLength(6);
    expect(BEHAVIOR_LIST.filter((b) => !b.extension)).toHaveLength(24);
    expect(BEHAVIOR_LIST.map((b) => b.kind)).toEqual(Object.keys(BEHAVIORS));
    expect(behaviorsIn('Liveliness').map((b) => b.label)).toEqual([
      'Position Liveliness',
      'Orientation Liveliness',
      'Joint Liveliness',
      'Relative Motion Liveliness',
    ]);
  });

  it('gives every kind a default goal of its goal type and a schema-valid default behaviour', () => {
    for (const b of BEHAVIOR_LIST) {
      const goal = defaultGoal(b.kind);
      expect(goal?.type ?? null, b.kind).toBe(b.goalType);
      if (goal) expect(goalSchema.safeParse(goal).success, b.kind).toBe(true);
      const behavior = defaultBehavior(b.kind, { links: ['base', 'hand'], joints: ['j1', 'j2'] });
      expect(behaviorSchema.safeParse(behavior).success, b.kind).toBe(true);
    }
    expect(defaultBehavior('DistanceMatch', { links: ['base', 'mid', 'hand'], joints: [] })).toEqual({ kind: 'DistanceMatch', link1: 'base', link2: 'hand' });
    expect(defaultBehavior('JointMirroring', { links: [], joints: ['j1', 'j2'] })).toEqual({ kind: 'JointMirroring', joint1: 'j1', joint2: 'j2' });
  });

  it('targets the end effector, not the last link of the file, for single links and the second of a pair', () => {
    const names = { links: ['base', 'hand', 'wheel'], joints: ['j1'], endEffector: 'hand' };
    for (const kind of ['PositionMatch', 'OrientationMatch', 'PositionLiveliness', 'OrientationLiveliness'] as const)
      expect(defaultBehavior(kind, names)).toMatchObject({ link: 'hand' });
    expect(defaultBehavior('DistanceMatch', names)).toEqual({ kind: 'DistanceMatch', link1: 'base', link2: 'hand' });
    // an end effector the robot lacks falls back to the last link
    expect(defaultBehavior('PositionMatch', { ...names, endEffector: 'tool0' })).toEqual({ kind: 'PositionMatch', link: 'wheel' });
  });

  it('starts pose and joint goals where the robot is now', () => {
    const pose = { translation: [0.3, -0.1, 0.6] as [number, number, number], rotation: [1, 0, 0, 0] as [number, number, number, number] };
    const names = {
      links: ['base', 'hand'],
      joints: ['j1', 'j2'],
      endEffector: 'hand',
      poseOf: (l: string) => (l === 'hand' ? pose : null),
      jointValue: (j: string) => (j === 'j1' ? 0.7 : null),
    };
    expect(newBehavior('PositionMatch', names).goal).toEqual({ type: 'Translation', value: [0.3, -0.1, 0.6] });
    expect(newBehavior('OrientationMatch', names).goal).toEqual({ type: 'Rotation', value: [1, 0, 0, 0] });
    expect(newBehavior('PositionBounding', names).goal).toMatchObject({ type: 'Ellipse', translation: [0.3, -0.1, 0.6] });
    expect(newBehavior('OrientationBounding', names).goal).toMatchObject({ type: 'RotationRange', rotation: [1, 0, 0, 0] });
    expect(newBehavior('JointMatch', names).goal).toEqual({ type: 'Scalar', value: 0.7 });
    expect(newBehavior('JointBounding', names).goal).toEqual({ type: 'ScalarRange', value: 0.7, delta: 0.5 });
    // offsets and amplitudes do not take the pose
    expect(newBehavior('PositionMirroring', names).goal).toEqual({ type: 'Translation', value: [0, 0, 0] });
    expect(newBehavior('OrientationMirroring', names).goal).toEqual({ type: 'Rotation', value: [0, 0, 0, 1] });
    expect(newBehavior('PositionLiveliness', names).goal).toEqual({ type: 'Size', value: [0.03, 0.03, 0.03] });
    // no solved pose yet: the fixed defaults
    expect(newBehavior('PositionMatch', { links: ['hand'], joints: [] }).goal).toEqual({ type: 'Translation', value: [0.4, 0, 0.5] });
  });

  it('gives each goal a unit and a simulator handle that fit its parameters', () => {
    for (const b of BEHAVIOR_LIST) {
      const keys = b.params.map((p) => p.key);
      if (b.goal?.unit === 'joint') expect(keys.includes('joint') || keys.includes('joint1'), b.kind).toBe(true);
      if (b.goal?.gizmo === 'rotation') expect(keys, b.kind).toContain('link');
      if (b.goal?.gizmo === 'jointArc') expect(keys, b.kind).toContain('joint');
    }
    // offsets, amplitudes and distances are not places: no handle
    for (const kind of ['PositionMirroring', 'OrientationMirroring', 'JointMirroring', 'DistanceMatch', 'PositionLiveliness', 'JointLiveliness'] as const)
      expect(BEHAVIORS[kind].goal?.gizmo, kind).toBeUndefined();
    expect(BEHAVIORS.PositionBounding.goal?.gizmo).toBe('ellipse');
    expect(BEHAVIORS.CenterOfMass.goal?.gizmo).toBe('point');
    expect(BEHAVIORS.OrientationLiveliness.goal?.unit).toBe('degrees');
    expect(BEHAVIORS.JointMirroring.goal?.unit).toBe('joint');
  });
});
