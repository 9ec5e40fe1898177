// Where a new state goes on the canvas: the free spot nearest to where the designer is looking.
// Pure (canvas coordinates; rectangles are top-left + size).
import type { Point, Size } from '../program/layout';
import type { Rect } from './edgeRoute';

/** How many rings of grid points `freeSpot` searches before it gives up (and keeps the wanted point). */
const MAX_RING = 399;

/**
 * A top-left corner near putting the box's centre on `center` where a box of `size` keeps `gap` px
 * from every rectangle of `occupied`: searched on a `step` px grid, square ring after ring outwards,
 * the closest free point of the first ring that has one.
 */
export function freeSpot(occupied: Rect[], size: Size, center: Point, gap = 40, step = 20): Point {
  const origin = { x: Math.round(center.x - size.width / 2), y: Math.round(center.y - size.height / 2) };
  // Grid point (i, j) is origin + (i, j)·step. A box there overlaps r exactly when the point is
  // strictly inside r grown by the gap and the box's size: each rectangle marks the points it
  // blocks, once, so testing a point is a look-up (a large program has hundreds of states).
  const span = 2 * MAX_RING + 1;
  const blocked = new Uint8Array(span * span);
  const inside = (lo: number, hi: number, o: number): [number, number] => [
    Math.max(-MAX_RING, Math.floor((lo - o) / step) + 1),
    Math.min(MAX_RING, Math.ceil((hi - o) / step) - 1),
  ];
  for (const r of occupied) {
    const [i0, i1] = inside(r.x - size.width - gap, r.x + r.width + gap, origin.x);
    const [j0, j1] = inside(r.y - size.height - gap, r.y + r.height + gap, origin.y);
    for (let j = j0; j <= j1 && i0 <= i1; j++) blocked.fill(1, (j + MAX_RING) * span + i0 + MAX_RING, (j + MAX_RING) * span + i1 + MAX_RING + 1);
  }
  const free = (i: number, j: number) => blocked[(j + MAX_RING) * span + i + MAX_RING] === 0;
  if (free(0, 0)) return origin;
  for (let ring = 1; ring <= MAX_RING; ring++) {
    let best: [number, number] | null = null;
    let bestDistance = Infinity;
    for (let k = -ring; k <= ring; k++) {
      for (const [i, j] of [
        [k, -ring],
        [k, ring],
        [-ring, k],
        [ring, k],
      ]) {
        const d = Math.hypot(i, j);
        if (d < bestDistance && free(i, j)) {
          best = [i, j];
          bestDistance = d;
        }
      }
    }
    if (best) return { x: origin.x + best[0] * step, y: origin.y + best[1] * step };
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
