import { describe, expect, it } from 'vitest';
import { newProgram } from './newProgram';
import { isRefusal } from './stateEdits';
import type { Program } from './types';
import { addShape, moveShape, removeShape, resizeShape } from './environmentEdits';

describe('environment edits', () => {
  it('adds objects with free names, moves, resizes and removes them', () => {
    let p = newProgram();
    p = addShape(p, 'Box').program;
    const second = addShape(p, 'Box');
    expect(second.name).toBe('box 2');
    p = second.program;
    p = moveShape(p, 'box 1', { translation: [1, 2, 3], rotation: [0, 0, 0, 1] }) as Program;
    expect(p.environment[0].pose.translation).toEqual([1, 2, 3]);
    p = resizeShape(p, 'box 1', [2, 1, 0.5]) as Program;
    expect(p.environment[0]).toMatchObject({ type: 'Box', size: [0.3, 0.15, 0.075] });
    p = addShape(p, 'Capsule').program;
    p = resizeShape(p, 'capsule 1', [2, 1, 3]) as Program;
    expect(p.environment[2]).toMatchObject({ radius: 0.1, length: expect.closeTo(0.6, 12) });
    p = removeShape(p, 'box 2') as Program;
    expect(p.environment.map((s) => s.name)).toEqual(['box 1', 'capsule 1']);
  });

  it('refuses unknown objects and sizes that vanish', () => {
    const p = addShape(newProgram(), 'Sphere').program;
    expect(isRefusal(moveShape(p, 'nope', p.environment[0].pose))).toBe(true);
    expect(resizeShape(p, 'sphere 1', [0, 0, 0])).toEqual({ refused: 'An object must be at least 5 mm in every dimension.' });
  });
});
