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

  it('answers as a fresh book would, over random adds, measures, moves and removals of states', () => {
    let seed = 5;
    const rand = () => (seed = (seed * 1664525 + 1013904223) >>> 0) / 2 ** 32;
    const box = (): Box => ({ x: Math.round(rand() * 2400), y: Math.round(rand() * 1600), width: 250, height: 80 + Math.round(rand() * 200) });
    let canvas: Record<string, Box> = Object.fromEntries(Array.from({ length: 40 }, (_, i) => [`s${i}`, box()]));
    const ts = Array.from({ length: 30 }, (_, i) => timer(`t${i}`, `s${i}`, `s${(i * 7 + 3) % 40}`));
    const lanes = edgeLanes(ts, label);
    const book = new RouteBook();
    book.setTransitions(ts, lanes);
    let kept = 0; // adds that left a transition's route object as it was
    let last: Record<string, unknown> = {};
    for (let step = 0; step < 200; step++) {
      const r = rand();
      const ids = Object.keys(canvas);
      const pick = ids[Math.floor(rand() * ids.length)];
      if (r < 0.35)
        canvas = { ...canvas, [`n${step}`]: box() }; // a state added, measured at once
      else if (r < 0.5)
        canvas = { ...canvas, [`m${step}`]: { ...box(), width: 0 } }; // added, not measured yet
      else if (r < 0.6)
        canvas = Object.fromEntries(Object.entries(canvas).map(([id, b]) => [id, b.width === 0 ? { ...b, width: 250 } : b])); // measured
      else if (r < 0.8) canvas = { ...canvas, [pick]: { ...canvas[pick], x: canvas[pick].x + Math.round((rand() - 0.5) * 300) } };
      else {
        const { [pick]: _gone, ...rest } = canvas;
        canvas = rest;
      }
      const s = store(canvas);
      book.update(s);
      const fresh = new RouteBook();
      fresh.setTransitions(ts, lanes);
      fresh.update(s);
      for (const t of ts) {
        const [got, want] = [book.route(t.id), fresh.route(t.id)];
        expect(got && { path: got.path, x: got.labelX, y: got.labelY }).toEqual(want && { path: want.path, x: want.labelX, y: want.labelY });
        if (r < 0.35 && got && got === last[t.id]) kept++;
      }
      last = Object.fromEntries(ts.map((t) => [t.id, book.route(t.id)]));
    }
    expect(kept).toBeGreaterThan(0);
  });
});
