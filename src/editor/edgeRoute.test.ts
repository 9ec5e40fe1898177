import { describe, expect, it } from 'vitest';
import type { Transition } from '../program/types';
import { crosses, borderPoint, edgeLanes, labelStep, routeEdge, type Rect } from './edgeRoute';

const tr = (id: string, from: string, to: string, label = 'x'): Transition => ({ id, from, to, trigger: { type: 'event', label }, blend: 1 });
const label = { width: 150, height: 22 };
/** Axis-aligned boxes of `size` centred on two points overlap? */
const labelsOverlap = (a: { labelX: number; labelY: number }, b: { labelX: number; labelY: number }) =>
  Math.abs(a.labelX - b.labelX) < label.width && Math.abs(a.labelY - b.labelY) < label.height;

describe('edgeLanes', () => {
  it('gives opposite transitions between the same states two lanes, others one', () => {
    const lanes = edgeLanes([tr('a', 'idle', 'greet', 'person approaches'), tr('b', 'greet', 'idle'), tr('c', 'on', 'idle')], (t) =>
      t.trigger.type === 'event' ? t.trigger.label : '',
    );
    expect(lanes.a).toEqual({ index: 0, count: 2, forward: false, widestLabel: 'person approaches' });
    expect(lanes.b).toEqual({ index: 1, count: 2, forward: true, widestLabel: 'person approaches' });
    expect(lanes.c).toMatchObject({ index: 0, count: 1 });
  });
});

describe('borderPoint', () => {
  const r: Rect = { x: 0, y: 0, width: 200, height: 100 };
  it('leaves by the side facing the point', () => {
    expect(borderPoint(r, { x: 500, y: 50 })).toEqual({ x: 200, y: 50 });
    expect(borderPoint(r, { x: 100, y: -300 })).toEqual({ x: 100, y: 0 });
    expect(borderPoint(r, { x: 100, y: 400 }, 2)).toEqual({ x: 100, y: 102 });
    expect(borderPoint(r, { x: 100, y: 50 })).toEqual({ x: 100, y: 50 });
  });
});

describe('labelStep', () => {
  it('is 0 across a horizontal line (the lanes are apart already), a label height along a vertical one', () => {
    expect(labelStep({ x: 1, y: 0 }, { x: 0, y: 1 }, label, 30, 6)).toBe(0);
    expect(Math.abs(labelStep({ x: 0, y: 1 }, { x: -1, y: 0 }, label, 30, 6))).toBe(28);
    expect(Math.abs(labelStep({ x: Math.SQRT1_2, y: Math.SQRT1_2 }, { x: -Math.SQRT1_2, y: Math.SQRT1_2 }, label, 30, 6))).toBeCloseTo(
      (28 - 30 * Math.SQRT1_2) / Math.SQRT1_2,
    );
  });
});

describe('routeEdge', () => {
  const idle: Rect = { x: 0, y: 0, width: 220, height: 140 };
  const one = { index: 0, count: 1, forward: true, widestLabel: '' };

  it('a lone transition is a straight line between the facing borders', () => {
    const r = routeEdge(idle, { x: 400, y: 0, width: 220, height: 140 }, one, label);
    expect(r.path).toBe('M 220,70 L 398,70');
    expect([r.labelX, r.labelY]).toEqual([309, 70]);
  });

  it.each([
    ['side by side', { x: 400, y: 20, width: 220, height: 180 }],
    ['one above the other', { x: 40, y: 320, width: 220, height: 180 }],
    ['diagonal', { x: 380, y: 300, width: 220, height: 180 }],
    ['steep', { x: 100, y: 240, width: 260, height: 200 }],
    ['close together', { x: 0, y: 200, width: 220, height: 180 }],
    ['wide apart, shallow', { x: 900, y: 120, width: 220, height: 180 }],
  ])('opposite transitions (%s) bend to either side and their labels do not overlap', (_, greet) => {
    const lanes = edgeLanes([tr('go', 'idle', 'greet'), tr('back', 'greet', 'idle')], () => '');
    const go = routeEdge(idle, greet, lanes.go, label);
    const back = routeEdge(greet, idle, lanes.back, label);
    expect(go.path).toMatch(/ Q /);
    expect(back.path).toMatch(/ Q /);
    expect(labelsOverlap(go, back)).toBe(false);
    // each still runs from its own source's border to its own target's border
    const within = (p: { x: number; y: number }, r: Rect, gap: number) =>
      p.x >= r.x - gap - 1e-9 && p.x <= r.x + r.width + gap + 1e-9 && p.y >= r.y - gap - 1e-9 && p.y <= r.y + r.height + gap + 1e-9;
    expect(within(go.source, idle, 0) && within(go.target, greet, 2)).toBe(true);
    expect(within(back.source, greet, 0) && within(back.target, idle, 2)).toBe(true);
  });
});

describe('routeEdge around other states', () => {
  const top: Rect = { x: 0, y: 0, width: 220, height: 140 };
  const middle: Rect = { x: 0, y: 240, width: 220, height: 140 };
  const bottom: Rect = { x: 0, y: 480, width: 220, height: 140 };
  const one = { index: 0, count: 1, forward: true, widestLabel: '' };

  it('a transition that would run through another state bends round it', () => {
    const plain = routeEdge(bottom, top, one, label);
    expect(plain.path).toMatch(/ L /);
    const round = routeEdge(bottom, top, one, label, [middle]);
    expect(round.path).toMatch(/ Q /);
    // its label is beside the state in the way, not on it
    expect(round.labelX < middle.x || round.labelX > middle.x + middle.width).toBe(true);
  });

  it('stays straight when nothing is in the way', () => {
    expect(routeEdge(top, middle, one, label, [bottom]).path).toMatch(/ L /);
  });

  it('routes the same with a canvas of 400 states as with the ones near it', () => {
    const grid: Rect[] = Array.from({ length: 400 }, (_, n) => ({ x: 2000 + 260 * (n % 20), y: 160 * Math.floor(n / 20), width: 220, height: 140 }));
    const cases: [Rect, Rect, Rect[]][] = [
      [bottom, top, [middle]],
      [top, middle, [bottom]],
    ];
    for (const [from, to, others] of cases) {
      expect(routeEdge(from, to, one, label, [...grid, ...others])).toEqual(routeEdge(from, to, one, label, others));
    }
    // and among them: a route across the grid still bends round the states in its way
    expect(
      routeEdge(
        grid[0],
        grid[40],
        one,
        label,
        grid.filter((_, n) => n !== 0 && n !== 40),
      ).path,
    ).toMatch(/ Q /);
  });
});

describe('crosses', () => {
  /** Every point of the curve against every obstacle: what `crosses` must answer. */
  function naive(s: { x: number; y: number }, c: { x: number; y: number } | null, e: { x: number; y: number }, obstacles: Rect[], gap = 6) {
    const m = c ?? { x: (s.x + e.x) / 2, y: (s.y + e.y) / 2 };
    for (let i = 1; i < 24; i++) {
      const t = i / 24;
      const p = { x: (1 - t) ** 2 * s.x + 2 * (1 - t) * t * m.x + t * t * e.x, y: (1 - t) ** 2 * s.y + 2 * (1 - t) * t * m.y + t * t * e.y };
      if (obstacles.some((r) => p.x > r.x - gap && p.x < r.x + r.width + gap && p.y > r.y - gap && p.y < r.y + r.height + gap)) return true;
    }
    return false;
  }

  it('answers as testing every point against every obstacle does, over random curves and canvases', () => {
    let seed = 11;
    const rand = () => (seed = (seed * 1664525 + 1013904223) >>> 0) / 2 ** 32;
    const point = () => ({ x: rand() * 2000, y: rand() * 1500 });
    let crossed = 0;
    for (let n = 0; n < 400; n++) {
      const obstacles = Array.from({ length: 1 + Math.floor(rand() * 30) }, () => ({ ...point(), width: 50 + rand() * 200, height: 30 + rand() * 200 }));
      const [s, e, c] = [point(), point(), rand() < 0.3 ? null : point()];
      const want = naive(s, c, e, obstacles);
      expect(crosses(s, c, e, obstacles)).toBe(want);
      if (want) crossed++;
    }
    expect(crossed).toBeGreaterThan(100); // both answers are exercised
    expect(crossed).toBeLessThan(390);
  });
});
