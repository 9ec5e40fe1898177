import { describe, expect, it } from 'vitest';
import type { Goal, Quat } from '../solver/types';
import { blendProgress, mixTargets, sharedPairs, type Targets } from './blend';
import { interpolateGoal, slerp, smoothstep } from './interpolate';

const angle = (a: Quat, b: Quat) => 2 * Math.acos(Math.min(1, Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])));
const zRot = (theta: number): Quat => [0, 0, Math.sin(theta / 2), Math.cos(theta / 2)];

describe('blending math', () => {
  it('smoothstep and blend progress hit their end points exactly', () => {
    expect([smoothstep(-1), smoothstep(0), smoothstep(0.5), smoothstep(1), smoothstep(2)]).toEqual([0, 0, 0.5, 1, 1]);
    expect(blendProgress({ start: 1, duration: 2 }, 0)).toBe(0);
    expect(blendProgress({ start: 1, duration: 2 }, 2)).toBe(0.5);
    expect(blendProgress({ start: 1, duration: 2 }, 5)).toBe(1);
    expect(blendProgress({ start: 1, duration: 0 }, 1)).toBe(1);
  });

  it('slerp follows the shorter arc at constant angular speed and returns the ends exactly', () => {
    const a = zRot(0.2);
    const b = zRot(1.4);
    expect(slerp(a, b, 0)).toEqual(a);
    expect(slerp(a, b, 1)).toEqual(b);
    expect(angle(slerp(a, b, 0.25), zRot(0.5))).toBeLessThan(1e-12);
    const flipped = b.map((x) => -x) as Quat; // same rotation, other hemisphere
    expect(angle(slerp(a, flipped, 0.5), zRot(0.8))).toBeLessThan(1e-12);
    expect(() => slerp([0, 0, 0, 0], b, 0.5)).toThrow('not a unit quaternion');
  });

  it('interpolates every goal type', () => {
    const cases: [Goal, Goal, Goal][] = [
      [
        { type: 'Translation', value: [0, 0, 0] },
        { type: 'Translation', value: [1, 2, 3] },
        { type: 'Translation', value: [0.5, 1, 1.5] },
      ],
      [
        { type: 'Size', value: [0, 0, 0] },
        { type: 'Size', value: [2, 2, 2] },
        { type: 'Size', value: [1, 1, 1] },
      ],
      [
        { type: 'Scalar', value: -1 },
        { type: 'Scalar', value: 1 },
        { type: 'Scalar', value: 0 },
      ],
      [
        { type: 'ScalarRange', value: 0, delta: 0.2 },
        { type: 'ScalarRange', value: 1, delta: 0.4 },
        { type: 'ScalarRange', value: 0.5, delta: 0.30000000000000004 },
      ],
    ];
    for (const [from, to, mid] of cases) expect(interpolateGoal(from, to, 0.5)).toEqual(mid);
    const e = interpolateGoal(
      { type: 'Ellipse', translation: [0, 0, 0], rotation: zRot(0), size: [1, 1, 1] },
      { type: 'Ellipse', translation: [1, 0, 0], rotation: zRot(1), size: [3, 1, 1] },
      0.5,
    );
    expect(e).toMatchObject({ translation: [0.5, 0, 0], size: [2, 1, 1] });
    expect(angle((e as { rotation: Quat }).rotation, zRot(0.5))).toBeLessThan(1e-12);
    const rr = interpolateGoal({ type: 'RotationRange', rotation: zRot(0), delta: 0 }, { type: 'RotationRange', rotation: zRot(1), delta: 1 }, 0.5);
    expect(rr).toMatchObject({ delta: 0.5 });
    // Different types cannot be mixed: the target state's goal wins.
    expect(interpolateGoal({ type: 'Scalar', value: 1 }, { type: 'Translation', value: [1, 1, 1] }, 0.1)).toEqual({ type: 'Translation', value: [1, 1, 1] });
  });

  it('cross-fades weights: shared ones lerp, leaving ones fade to 0, new ones fade in from 0', () => {
    const from: Targets = { weights: { shared: 10, leaving: 40 }, goals: { shared: { type: 'Scalar', value: 0 }, leaving: { type: 'Scalar', value: 5 } } };
    const to: Targets = { weights: { shared: 30, arriving: 20 }, goals: { shared: { type: 'Scalar', value: 1 }, arriving: { type: 'Scalar', value: 9 } } };
    expect(mixTargets(from, to, 0)).toEqual({ weights: { shared: 10, leaving: 40, arriving: 0 }, goals: { ...from.goals, arriving: to.goals.arriving } });
    expect(mixTargets(from, to, 0.5)).toEqual({
      weights: { shared: 20, leaving: 20, arriving: 10 },
      goals: { shared: { type: 'Scalar', value: 0.5 }, leaving: { type: 'Scalar', value: 5 }, arriving: { type: 'Scalar', value: 9 } },
    });
    expect(mixTargets(from, to, 1)).toBe(to);
  });
});

describe('shared properties across states', () => {
  const identity = (name: string) => ({ reachA: 'hand', reachB: 'hand', headA: 'head' })[name];
  it('pairs objectives doing the same thing and slides their goal from one state to the next', () => {
    const from: Targets = {
      weights: { reachA: 50, reachB: 0, headA: 10 },
      goals: { reachA: { type: 'Scalar', value: 0 }, headA: { type: 'Scalar', value: 3 } },
    };
    const to: Targets = { weights: { reachA: 0, reachB: 50, headA: 0 }, goals: { reachB: { type: 'Scalar', value: 1 } } };
    const pairs = sharedPairs(from, to, identity);
    expect(pairs).toEqual([['reachB', 'reachA']]);
    const mid = mixTargets(from, to, 0.5, pairs);
    expect(mid.goals.reachA).toEqual({ type: 'Scalar', value: 0.5 });
    expect(mid.goals.reachB).toEqual({ type: 'Scalar', value: 0.5 });
    expect(mid.weights).toEqual({ reachA: 25, reachB: 25, headA: 5 });
    expect(mixTargets(from, to, 0, pairs).goals.reachB).toEqual({ type: 'Scalar', value: 0 });
    expect(mixTargets(from, to, 1, pairs)).toBe(to);
  });
});
