import { describe, expect, it } from 'vitest';
import { OBJECTIVE_GOAL_TYPES } from '../solver/types';
import { BEHAVIOR_LIST, CATEGORIES, behaviorsIn, defaultBehavior, defaultGoal } from './behaviors';
import { behaviorSchema, goalSchema } from './schema';

describe('behavior catalog', () => {
  it('holds the paper’s 24 properties in six categories, plus the Extend example', () => {
    expect(CATEGORIES).toHaveLength(6);
    expect(BEHAVIOR_LIST.filter((b) => !b.extension)).toHaveLength(24);
    expect(BEHAVIOR_LIST.map((b) => b.kind).sort()).toEqual(Object.keys(OBJECTIVE_GOAL_TYPES).sort());
    expect(behaviorsIn('Liveliness').map((b) => b.label)).toEqual(['Position Liveliness', 'Orientation Liveliness', 'Joint Liveliness', 'Relative Motion Liveliness']);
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
});
