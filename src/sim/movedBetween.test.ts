import { describe, expect, it } from 'vitest';
import type { SolverState } from '../solver/types';
import { movedBetween } from './movedBetween';

const state = (joints: number[], x = 0, proximity: SolverState['proximity'] = []) =>
  ({ jointValues: joints, origin: { translation: [x, 0, 0], rotation: [0, 0, 0, 1] }, proximity }) as unknown as SolverState;

describe('movedBetween', () => {
  it('is false for a robot standing still, true when a joint or the base moves', () => {
    expect(movedBetween(state([0.1, 0.2]), state([0.1, 0.2]))).toBe(false);
    expect(movedBetween(state([0.1, 0.2]), state([0.1, 0.2000001]))).toBe(true);
    expect(movedBetween(state([0.1]), state([0.1], 0.01))).toBe(true);
    expect(movedBetween(state([0.1]), state([0.1, 0]))).toBe(true);
  });

  it('is true from or to no frame, and while proximity pairs are listed (they are drawn)', () => {
    expect(movedBetween(null, state([0]))).toBe(true);
    expect(movedBetween(state([0]), null)).toBe(true);
    expect(movedBetween(null, null)).toBe(false);
    const pair = [{ link1: 'a', link2: 'b', distance: 0.1 }] as unknown as SolverState['proximity'];
    expect(movedBetween(state([0], 0, pair), state([0], 0, pair))).toBe(true);
  });
});
