// Where a new state goes on the canvas: the free spot nearest to where the designer is looking.
// Pure (canvas coordinates; rectangles are top-left + size).
import type { Point, Size } from '../program/layout';
import type { Rect } from './edgeRoute';

/**
 * A top-left corner near putting the box's centre on `center` where a box of `size` keeps `gap` px
 * from every rectangle of `occupied`: searched on a `step` px grid, square ring after ring outwards,
 * the closest free point of the first ring that has one.
 */
export function freeSpot(occupied: Rect[], size: Size, center: Point, gap = 40, step = 20): Point {
  const origin = { x: Math.round(center.x - size.width / 2), y: Math.round(center.y - size.height / 2) };
  // each rectangle grown by the gap and the box's size: the box at p overlaps r exactly when p is inside
  const blocked = occupied.map((r) => ({ x0: r.x - size.width - gap, x1: r.x + r.width + gap, y0: r.y - size.height - gap, y1: r.y + r.height + gap }));
  const freeOf = (near: typeof blocked) => (p: Point) => !near.some((b) => p.x > b.x0 && p.x < b.x1 && p.y > b.y0 && p.y < b.y1);
  if (freeOf(blocked)(origin)) return origin;
  for (let ring = 1; ring < 400; ring++) {
    // a ring's points lie on a square: only the rectangles reaching into that square can block them
    const [lo, hi] = [-ring * step, ring * step];
    const free = freeOf(blocked.filter((b) => b.x1 > origin.x + lo && b.x0 < origin.x + hi && b.y1 > origin.y + lo && b.y0 < origin.y + hi));
    let best: Point | null = null;
    let bestDistance = Infinity;
    for (let i = -ring; i <= ring; i++) {
      for (const [dx, dy] of [
        [i, -ring],
        [i, ring],
        [-ring, i],
        [ring, i],
      ]) {
        const p = { x: origin.x + dx * step, y: origin.y + dy * step };
        const d = Math.hypot(dx, dy);
        if (d < bestDistance && free(p)) {
          best = p;
          bestDistance = d;
        }
      }
    }
    if (best) return best;
  }
  return origin;
}

/** Where a new state is meant to go: right of the selected state when there is one, else the middle of the view. */
export function preferredCenter(visible: Rect, selected: Rect | null, size: Size, gap = 60): Point {
  if (selected) return { x: selected.x + selected.width + gap + size.width / 2, y: selected.y + size.height / 2 };
  return { x: visible.x + visible.width / 2, y: visible.y + visible.height / 2 };
}

/** True when `inner` lies wholly inside `outer`. */
export const contains = (outer: Rect, inner: Rect) =>
  inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.width <= outer.x + outer.width && inner.y + inner.height <= outer.y + outer.height;
