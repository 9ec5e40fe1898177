import { describe, expect, it } from 'vitest';
import { autoLayout, estimateStateSize, extent, fitZoom, layeredPositions, placeStates, transitionLabel, type Size } from './layout';
import { twoStateProgram } from './testPrograms';
import type { Program } from './types';

const sizesOf = (p: Program): Record<string, Size> => Object.fromEntries(p.states.map((s) => [s.id, estimateStateSize(s)]));
const overlap = (a: { x: number; y: number } & Size, b: { x: number; y: number } & Size) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

describe('layeredPositions', () => {
  const program = twoStateProgram();
  const sizes = sizesOf(program);

  it.each(['LR', 'TB'] as const)('%s: states in ranks from Power On, none overlapping, the box at the origin', (direction) => {
    const pos = layeredPositions(program, sizes, direction);
    const axis = direction === 'LR' ? 'x' : 'y';
    expect(pos.on[axis]).toBeLessThan(pos.reach[axis]);
    expect(pos.reach[axis]).toBeLessThan(pos.rest[axis]);
    const boxes = program.states.map((s) => ({ ...pos[s.id], ...sizes[s.id] }));
    for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) expect(overlap(boxes[i], boxes[j])).toBe(false);
    expect(Math.min(...boxes.map((b) => b.x))).toBe(0);
    expect(Math.min(...boxes.map((b) => b.y))).toBe(0);
    for (const p of Object.values(pos)) expect(Number.isInteger(p.x) && Number.isInteger(p.y)).toBe(true);
  });

  it('keeps room between ranks for the widest transition label (left to right)', () => {
    const pos = layeredPositions(program, sizes, 'LR');
    const gap = pos.rest.x - (pos.reach.x + sizes.reach.width);
    expect(gap).toBeGreaterThanOrEqual(0.6 * (transitionLabel(program.transitions[1]).length * 6.2 + 18) - 1);
  });

  it('uses measured sizes when given, estimates otherwise', () => {
    const wide = { ...sizes, reach: { width: 600, height: 80 } };
    const pos = layeredPositions(program, wide, 'LR');
    expect(pos.rest.x - pos.reach.x).toBeGreaterThanOrEqual(600);
  });
});

describe('autoLayout', () => {
  const program = twoStateProgram();
  const sizes = sizesOf(program);

  it('picks the direction that fits the view at the larger zoom', () => {
    expect(autoLayout(program, sizes, { width: 1600, height: 400 }).direction).toBe('LR');
    expect(autoLayout(program, sizes, { width: 300, height: 1600 }).direction).toBe('TB');
    const tall = autoLayout(program, sizes, { width: 300, height: 1600 });
    const lr = layeredPositions(program, sizes, 'LR');
    expect(fitZoom(extent(program, sizes, tall.positions), { width: 300, height: 1600 })).toBeGreaterThan(
      fitZoom(extent(program, sizes, lr), { width: 300, height: 1600 }),
    );
  });

  it('placeStates moves every state in one new program and leaves the rest alone', () => {
    const { positions } = autoLayout(program, sizes, { width: 800, height: 600 });
    const next = placeStates(program, positions);
    expect(next).not.toBe(program);
    expect(next.states.map((s) => s.position)).toEqual(program.states.map((s) => positions[s.id]));
    expect(next.transitions).toBe(program.transitions);
    expect(program.states[0].position).toEqual({ x: 0, y: 0 });
  });
});

describe('sizes and fit', () => {
  it('estimates a state by its rows; Power On / Off are small', () => {
    const [on, reach] = twoStateProgram().states;
    expect(estimateStateSize(on)).toEqual({ width: 130, height: 40 });
    expect(estimateStateSize(reach).height).toBe(42 + 3 * 26);
    expect(estimateStateSize({ ...reach, collapsed: true }).height).toBe(42 + 26);
  });

  it('fitZoom is the smaller of the two ratios', () => {
    expect(fitZoom({ width: 200, height: 100 }, { width: 400, height: 400 })).toBe(2);
    expect(fitZoom({ width: 200, height: 800 }, { width: 400, height: 400 })).toBe(0.5);
  });

  it('labels say the trigger and the blend', () => {
    const t = twoStateProgram().transitions;
    expect(transitionLabel(t[0])).toBe('after 1 s · 0.5 s');
    expect(transitionLabel(t[1])).toBe('on “person approaches” · 1 s');
  });
});
