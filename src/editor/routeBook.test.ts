import { describe, expect, it } from 'vitest';
import type { Transition } from '../program/types';
import { edgeLanes } from './edgeRoute';
import { RouteBook, routeOfRows, type CanvasNodes } from './routeBook';

type Box = { x: number; y: number; width: number; height: number };

/** React Flow's store as the book reads it: a new lookup (and state) on every change, like the store's. */
function store(boxes: Record<string, Box>): CanvasNodes {
  const node = (id: string, b: Box) => ({ id, internals: { positionAbsolute: { x: b.x, y: b.y } }, measured: { width: b.width, height: b.height } });
  return { nodeLookup: new Map(Object.entries(boxes).map(([id, b]) => [id, node(id, b)])) } as unknown as CanvasNodes;
}

const timer = (id: string, from: string, to: string): Transition => ({ id, from, to, trigger: { type: 'timer', seconds: 1 }, blend: 0.5 });
const label = (t: Transition) => `${t.id} label`;

describe('RouteBook', () => {
  const boxes: Record<string, Box> = {
    a: { x: 0, y: 0, width: 250, height: 100 },
    b: { x: 600, y: 0, width: 250, height: 100 },
    c: { x: 0, y: 400, width: 250, height: 100 },
    far: { x: 8000, y: 8000, width: 250, height: 100 },
  };
  const transitions = [timer('ab', 'a', 'b'), timer('ac', 'a', 'c')];

  it('routes each transition as routeEdge would from its states and the states in its reach', () => {
    const book = new RouteBook();
    const lanes = edgeLanes(transitions, label);
    book.setTransitions(transitions, lanes);
    book.update(store(boxes));
    const ab = book.route('ab');
    expect(ab?.path).toMatch(/^M 250,50 L 598,50$/);
    expect(book.route('ac')?.path).toMatch(/^M 125,100 L 125,398$/);
    // the same answer as a route made from scratch from the two states' rows
    expect(ab).toEqual(routeOfRows([0, 0, 250, 100, 600, 0, 250, 100], lanes.ab));
  });

  it('keeps a route object (and its revision) while nothing near its transition changes', () => {
    const book = new RouteBook();
    book.setTransitions(transitions, edgeLanes(transitions, label));
    const r0 = book.update(store(boxes));
    const ab = book.route('ab');
    // a far state moves: no route changes
    expect(book.update(store({ ...boxes, far: { ...boxes.far, x: 9000 } }))).toBe(r0);
    expect(book.route('ab')).toBe(ab);
    // a state moves between a and b: that transition bends round it, the other (whose reach it entered) keeps its route
    const ac = book.route('ac');
    const r1 = book.update(store({ ...boxes, far: { x: 380, y: 0, width: 100, height: 100 } }));
    expect(r1).toBeGreaterThan(r0);
    expect(book.route('ab')).not.toBe(ab);
    expect(book.route('ab')?.path).toMatch(/ Q /);
    expect(book.route('ac')).toBe(ac);
  });

  it('has no route while a state of the transition is not on the canvas, and one once it is', () => {
    const book = new RouteBook();
    const next = [...transitions, timer('ad', 'a', 'd')];
    book.setTransitions(next, edgeLanes(next, label));
    book.update(store(boxes));
    expect(book.route('ad')).toBeNull();
    book.update(store({ ...boxes, d: { x: 0, y: -400, width: 250, height: 100 } }));
    expect(book.route('ad')?.path).toMatch(/^M 125,0 L 125,-298$/);
  });

  it('forgets removed transitions and routes one anew when its states or lane change', () => {
    const book = new RouteBook();
    book.setTransitions(transitions, edgeLanes(transitions, label));
    const s = store(boxes);
    book.update(s);
    const ab = book.route('ab');
    // a second transition between a and b: both are bent into lanes
    const both = [...transitions, timer('ba', 'b', 'a')];
    book.setTransitions(both, edgeLanes(both, label));
    book.update(s);
    expect(book.route('ab')).not.toBe(ab);
    expect(book.route('ab')?.path).toMatch(/ Q /);
    expect(book.route('ba')?.path).toMatch(/ Q /);
    // retargeted to c
    const moved = [timer('ab', 'a', 'c')];
    book.setTransitions(moved, edgeLanes(moved, label));
    book.update(s);
    expect(book.route('ab')?.path).toMatch(/^M 125,100 L 125,398$/);
    expect(book.route('ba')).toBeNull();
    expect(book.route('ac')).toBeNull();
  });
});
