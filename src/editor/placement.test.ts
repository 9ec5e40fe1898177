import { describe, expect, it } from 'vitest';
import { overlaps } from './edgeRoute';
import { contains, freeSpot, preferredCenter } from './placement';
import type { Size } from '../program/layout';
import type { Rect } from './edgeRoute';

const size = { width: 200, height: 80 };

describe('freeSpot', () => {
  it('centres the box on the wanted point when it is free', () => {
    expect(freeSpot([], size, { x: 500, y: 300 })).toEqual({ x: 400, y: 260 });
  });

  it('moves off a state it would cover, to a nearby spot that keeps the gap', () => {
    const state = { x: 380, y: 240, width: 240, height: 160 };
    const at = freeSpot([state], size, { x: 500, y: 300 }, 40);
    expect(overlaps({ ...at, ...size }, state, 40)).toBe(false);
    expect(Math.hypot(at.x - 400, at.y - 260)).toBeLessThan(400);
  });

  it.each([2000, 5000])('looks past a crowded neighbourhood: a state %i px across over the wanted point', (across) => {
    // the nearest free spot is 50+ (or 125+) grid steps out: past the first window (or all of them)
    const big = { x: -across / 2, y: -across / 2, width: across, height: across };
    const at = freeSpot([big], size, { x: 0, y: 0 }, 40);
    expect(overlaps({ ...at, ...size }, big, 40)).toBe(false);
    // right against one of its sides, the nearest the grid allows
    const edge = across / 2 + 40;
    const clearance = Math.max(-edge - (at.x + 200), at.x - edge, -edge - (at.y + 80), at.y - edge);
    expect(clearance).toBeGreaterThanOrEqual(0);
    expect(clearance).toBeLessThan(20);
  });

  it('finds room among many states, never on one of them', () => {
    const row = Array.from({ length: 12 }, (_, i) => ({ x: i * 260, y: 0, width: 240, height: 200 }));
    for (let i = 0; i < 10; i++) {
      const at = freeSpot(row, size, { x: 600, y: 100 });
      expect(row.some((r) => overlaps({ ...at, ...size }, r, 40))).toBe(false);
      expect(Math.abs(at.y - 60)).toBeLessThan(400);
      row.push({ ...at, ...size });
    }
  });
});

/** The search as it reads, point by point: the oracle `freeSpot` must agree with. */
function scanned(occupied: Rect[], box: Size, center: { x: number; y: number }, gap = 40, step = 20) {
  const origin = { x: Math.round(center.x - box.width / 2), y: Math.round(center.y - box.height / 2) };
  const at = (i: number, j: number) => ({ x: origin.x + i * step, y: origin.y + j * step });
  const free = (i: number, j: number) => !occupied.some((r) => overlaps({ ...at(i, j), ...box }, r, gap));
  if (free(0, 0)) return origin;
  for (let ring = 1; ring < 400; ring++) {
    let best: [number, number, number] | null = null;
    for (let k = -ring; k <= ring; k++)
      for (const [i, j] of [
        [k, -ring],
        [k, ring],
        [-ring, k],
        [ring, k],
      ])
        if ((!best || i * i + j * j < best[2]) && free(i, j)) best = [i, j, i * i + j * j];
    if (best) return at(best[0], best[1]);
  }
  return origin;
}

it('freeSpot finds the spot the point-by-point search finds', () => {
  let seed = 11;
  const rand = () => (seed = (seed * 1664525 + 1013904223) >>> 0) / 2 ** 32;
  const int = (n: number) => Math.floor(rand() * n);
  for (let c = 0; c < 60; c++) {
    const rects = Array.from({ length: 1 + int(40) }, () => ({ x: int(2000), y: int(1200), width: 100 + int(200), height: 60 + int(300) }));
    const center = { x: int(2000), y: int(1200) };
    expect(freeSpot(rects, size, center)).toEqual(scanned(rects, size, center));
  }
});

describe('preferredCenter', () => {
  const visible = { x: -100, y: 50, width: 800, height: 600 };
  it('is right of the selected state, else the middle of the view', () => {
    expect(preferredCenter(visible, null, size)).toEqual({ x: 300, y: 350 });
    expect(preferredCenter(visible, { x: 0, y: 0, width: 220, height: 100 }, size, 60)).toEqual({ x: 380, y: 40 });
  });
});

describe('overlaps / contains', () => {
  it('tells rectangles apart by their gap', () => {
    const a = { x: 0, y: 0, width: 100, height: 100 };
    expect(overlaps(a, { x: 120, y: 0, width: 10, height: 10 })).toBe(false);
    expect(overlaps(a, { x: 120, y: 0, width: 10, height: 10 }, 30)).toBe(true);
    expect(contains(a, { x: 10, y: 10, width: 20, height: 20 })).toBe(true);
    expect(contains(a, { x: 90, y: 10, width: 20, height: 20 })).toBe(false);
  });
});
