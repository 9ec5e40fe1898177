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
  // blocks, once, in rows (j) and in columns (i), so a ring's four sides are four native scans.
  // the first and last grid index strictly inside (lo, hi) on an axis whose index 0 is at o
  const first = (lo: number, o: number) => Math.max(-MAX_RING, Math.floor((lo - o) / step) + 1);
  const last = (hi: number, o: number) => Math.min(MAX_RING, Math.ceil((hi - o) / step) - 1);
  const blocks: [number, number, number, number][] = [];
  let extent = 0; // every point of a ring beyond it is free
  for (const r of occupied) {
    const i0 = first(r.x - size.width - gap, origin.x);
    const i1 = last(r.x + r.width + gap, origin.x);
    const j0 = first(r.y - size.height - gap, origin.y);
    const j1 = last(r.y + r.height + gap, origin.y);
    if (i0 > i1 || j0 > j1) continue;
    blocks.push([i0, i1, j0, j1]);
    extent = Math.max(extent, -i0, i1, -j0, j1);
  }
  // most spots are a few rings out: search small windows of the grid first, all of it only when
  // they are full (the same answer: a ring's points are marked alike in each)
  const reach = Math.min(MAX_RING, extent + 1);
  for (const radius of new Set([...WINDOWS.map((r) => Math.min(r, reach)), reach])) {
    const found = nearestFreePoint(blocks, radius);
    if (found) return { x: origin.x + found[0] * step, y: origin.y + found[1] * step };
  }
  return origin;
}

/** The rings searched, window after window, before the whole reach of the occupied rectangles. */
const WINDOWS = [24, 96];

/** The grid point (i, j) nearest (0, 0) within `radius` rings that no block covers, or null. */
function nearestFreePoint(blocks: [number, number, number, number][], radius: number): [number, number] | null {
  const span = 2 * radius + 1;
  const [rows, columns] = scratchGrids(span * span);
  const at = (line: number, k: number) => (line + radius) * span + k + radius;
  for (const block of blocks) {
    // plain constants: destructuring made an array and an iterator a block, three searches an add
    const ia = Math.max(block[0], -radius);
    const ib = Math.min(block[1], radius);
    const ja = Math.max(block[2], -radius);
    const jb = Math.min(block[3], radius);
    if (ia > ib || ja > jb) continue;
    for (let j = ja; j <= jb; j++) rows.fill(1, at(j, ia), at(j, ib) + 1);
    for (let i = ia; i <= ib; i++) columns.fill(1, at(i, ja), at(i, jb) + 1);
  }
  if (rows[at(0, 0)] === 0) return [0, 0];
  // The nearest free point of the first ring that has one; of equally near ones the first in the
  // order (k, -ring), (k, ring), (-ring, k), (ring, k) for k rising.
  for (let ring = 1; ring <= radius; ring++) {
    const sides = [
      nearestFree(rows, -ring, ring, radius),
      nearestFree(rows, ring, ring, radius),
      nearestFree(columns, -ring, ring, radius),
      nearestFree(columns, ring, ring, radius),
    ];
    let best = -1;
    for (let side = 0; side < 4; side++) {
      const k = sides[side];
      if (k === null) continue;
      const b = best < 0 ? null : sides[best]!;
      if (b === null || Math.abs(k) < Math.abs(b) || (Math.abs(k) === Math.abs(b) && k < b)) best = side;
    }
    if (best < 0) continue;
    const k = sides[best]!;
    const points: [number, number][] = [
      [k, -ring],
      [k, ring],
      [-ring, k],
      [ring, k],
    ];
    return points[best];
  }
  return null;
}

/**
 * On line `line` (a row j of a grid of `radius`, or a column i of its transpose), the free point k
 * in [-ring, ring] nearest the middle, k < 0 first when two are as near; null when all are blocked.
 */
function nearestFree(grid: Uint8Array, line: number, ring: number, radius: number): number | null {
  const middle = (line + radius) * (2 * radius + 1) + radius;
  for (let d = 0; d <= ring; d++) {
    if (grid[middle - d] === 0) return -d;
    if (grid[middle + d] === 0) return d;
  }
  return null;
}

/** Two zeroed grids of `cells` each, in one buffer kept between searches (an add of a large program searched ~150 KB of new ones). */
let scratch = new Uint8Array(0);
function scratchGrids(cells: number): [Uint8Array, Uint8Array] {
  if (scratch.length < 2 * cells) scratch = new Uint8Array(2 * cells);
  const [rows, columns] = [scratch.subarray(0, cells), scratch.subarray(cells, 2 * cells)];
  rows.fill(0);
  columns.fill(0);
  return [rows, columns];
}

/** Where a new state is meant to go: right of the selected state when there is one, else the middle of the view. */
export function preferredCenter(visible: Rect, selected: Rect | null, size: Size, gap = 60): Point {
  if (selected) return { x: selected.x + selected.width + gap + size.width / 2, y: selected.y + size.height / 2 };
  return { x: visible.x + visible.width / 2, y: visible.y + visible.height / 2 };
}

/** True when `inner` lies wholly inside `outer`. */
export const contains = (outer: Rect, inner: Rect) =>
  inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.width <= outer.x + outer.width && inner.y + inner.height <= outer.y + outer.height;
