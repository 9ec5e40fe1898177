import { describe, expect, it } from 'vitest';
import type { ShapeSpec } from '../solver/types';
import { diffShapes } from './shapeDiff';

const box = (name: string, x = 0, size = 0.1): ShapeSpec => ({
  name,
  frame: 'world',
  type: 'Box',
  size: [size, size, size],
  pose: { translation: [x, 0, 0], rotation: [0, 0, 0, 1] },
});

describe('diffShapes', () => {
  it('adds, moves, resizes and deletes by name', () => {
    expect(diffShapes([], [box('a')])).toEqual([{ op: 'add', shape: box('a') }]);
    expect(diffShapes([box('a')], [box('a', 1)])).toEqual([{ op: 'move', name: 'a', pose: box('a', 1).pose }]);
    expect(diffShapes([box('a')], [box('a', 0, 0.3)])).toEqual([
      { op: 'delete', name: 'a' },
      { op: 'add', shape: box('a', 0, 0.3) },
    ]);
    expect(diffShapes([box('a'), box('b')], [box('b')])).toEqual([{ op: 'delete', name: 'a' }]);
    expect(diffShapes([box('a')], [box('a')])).toEqual([]);
  });
});
