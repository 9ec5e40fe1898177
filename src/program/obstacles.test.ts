import { describe, expect, it } from 'vitest';
import type { ShapeSpec, SolverState } from '../solver/types';
import { obstacleHits, obstacleIssues } from './obstacles';

const box = (name: string, frame = 'world'): ShapeSpec => ({
  name,
  frame,
  type: 'Box',
  size: [1, 1, 1],
  pose: { translation: [0, 0, 0], rotation: [0, 0, 0, 1] },
});
const near = (shape1: string, shape2: string, distance: number): SolverState['proximity'][number] => ({
  shape1,
  shape2,
  distance,
  points: [
    [0, 0, 0],
    [0, 0, 0],
  ],
});

describe('obstacles intersecting the robot', () => {
  it('lists each world obstacle with a negative distance once, at its deepest link', () => {
    const proximity = [
      near('Tibia', 'counter', -0.04),
      near('KneePitch', 'counter', -0.12),
      near('Head', 'shelf', 0.03),
      near('Tibia', 'KneePitch', -0.2),
      near('tray', 'Hand', -0.01),
    ];
    const hits = obstacleHits([box('shelf'), box('counter'), box('tray', 'Hand')], proximity);
    expect(hits).toEqual([{ obstacle: 'counter', link: 'KneePitch', depth: 0.12 }]);
    expect(obstacleIssues(hits, 'Pepper')).toEqual([
      {
        severity: 'warning',
        code: 'obstacleIntersects',
        target: { kind: 'shape', name: 'counter' },
        message: 'obstacle “counter” intersects Pepper (KneePitch, 12.0 cm deep) at its start pose: move the obstacle or the robot',
      },
    ]);
    expect(obstacleIssues([{ obstacle: 'post', link: 'tool0', depth: 0.004 }], 'UR5')[0].message).toBe(
      'obstacle “post” intersects UR5 (tool0, 4 mm deep) at its start pose: move the obstacle or the robot',
    );
  });
});
