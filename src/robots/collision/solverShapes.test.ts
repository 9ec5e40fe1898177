import { describe, expect, it } from 'vitest';
import type { ShapeSpec } from '../../solver/types';
import { solverLinkShapes } from './solverShapes';

const pose = (x: number) => ({ translation: [x, 0, 0] as [number, number, number], rotation: [0, 0, 0, 1] as [number, number, number, number] });
const capsule = (name: string, frame: string, x: number, length = 0.08, radius = 0.02): ShapeSpec => ({
  name,
  frame,
  pose: pose(x),
  type: 'Capsule',
  radius,
  length,
});

describe('solverLinkShapes', () => {
  it('drops finger-sized fitted shapes and keeps body-sized ones', () => {
    const out = solverLinkShapes([capsule('finger:fit0', 'finger', 0, 0.018, 0.012), capsule('arm:fit0', 'arm', 0, 0.2, 0.04)]);
    expect(out.map((s) => s.name)).toEqual(['arm:fit0']);
  });

  it('merges a fan of capsules on one link into one sphere that encloses them', () => {
    const fan = [0.01, 0.03, 0.05].map((x, i) => capsule(`wrist:fit${i}`, 'wrist', x));
    const [sphere] = solverLinkShapes(fan);
    expect(sphere).toMatchObject({ name: 'wrist:fit-merged', frame: 'wrist', type: 'Sphere' });
    if (sphere.type !== 'Sphere') return;
    expect(sphere.pose.translation[0]).toBeCloseTo(0.03);
    // The farthest capsule end: 0.02 from the centre + half length 0.04 + radius 0.02.
    expect(sphere.radius).toBeCloseTo(0.08);
  });

  it('passes convex hulls through untouched', () => {
    const hull: ShapeSpec = {
      name: 'link1:collision0',
      frame: 'link1',
      pose: pose(0),
      type: 'ConvexHull',
      points: [
        [0, 0, 0],
        [0.01, 0, 0],
        [0, 0.01, 0],
        [0, 0, 0.01],
      ],
    };
    expect(solverLinkShapes([hull])).toEqual([hull]);
  });
});
