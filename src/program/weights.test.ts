import { describe, expect, it } from 'vitest';
import type { GroupItem, PropertyItem } from './types';
import { formatWeight, inferWeights, inferredWeightsIgnoringOverrides } from './weights';

const p = (id: string, extra: Partial<PropertyItem> = {}): PropertyItem => ({ type: 'property', id, name: id, behavior: { kind: 'JointLimits' }, ...extra });
const g = (id: string, priority: GroupItem['priority'], items: PropertyItem[], muted = false): GroupItem => ({
  type: 'group',
  id,
  name: id,
  priority,
  items,
  muted,
});

describe('inferWeights', () => {
  it('gives the item at position i of N 50·e^(−i/N)', () => {
    const w = inferWeights([p('a'), p('b'), p('c'), p('d')]);
    expect(w.a).toBeCloseTo(50);
    expect(w.b).toBeCloseTo(50 * Math.exp(-1 / 4));
    expect(w.d).toBeCloseTo(50 * Math.exp(-3 / 4));
    expect(w.a).toBeGreaterThan(w.b);
  });

  it('scales group children by priority and decays inside the group (a group first = the reference rule)', () => {
    const w = inferWeights([g('crit', 'critical', [p('x'), p('y')]), p('after')]);
    expect(w.x).toBeCloseTo(50 * 50);
    expect(w.y).toBeCloseTo(50 * 50 * Math.exp(-1 / 2));
    expect(w.after).toBeCloseTo(50 * Math.exp(-1 / 2));
    const low = inferWeights([g('low', 'low', [p('l')])]);
    expect(low.l).toBeCloseTo(25);
  });

  it('counts a group’s own position (our improvement): moving it down lowers its children', () => {
    const top = inferWeights([g('g', 'high', [p('x')]), p('a')]);
    const bottom = inferWeights([p('a'), g('g', 'high', [p('x')])]);
    expect(top.x).toBeCloseTo(250);
    expect(bottom.x).toBeCloseTo(250 * Math.exp(-1 / 2));
  });

  it('mutes to 0 without moving the others, and lets an override win', () => {
    const w = inferWeights([p('a', { muted: true }), p('b', { weightOverride: 3 }), p('c')]);
    expect(w.a).toBe(0);
    expect(w.b).toBe(3);
    expect(w.c).toBeCloseTo(50 * Math.exp(-2 / 3));
    expect(inferWeights([g('g', 'standard', [p('x', { weightOverride: 7 })], true)]).x).toBe(0);
  });

  it('shows the inferred weight of overridden and muted properties', () => {
    const w = inferredWeightsIgnoringOverrides([p('a', { muted: true }), p('b', { weightOverride: 3 })]);
    expect(w.a).toBeCloseTo(50);
    expect(w.b).toBeCloseTo(50 * Math.exp(-1 / 2));
  });
});

describe('formatWeight', () => {
  it('shows one decimal below 100 and none from 100 up', () => {
    expect(formatWeight(38.94)).toBe('38.9');
    expect(formatWeight(0)).toBe('0.0');
    expect(formatWeight(250)).toBe('250');
    expect(formatWeight(99.96)).toBe('100');
  });
});
