// The states' rectangles as the transitions see them, and each transition's part of them: its two
// states and every other state within its route's reach (`routeReach`). Every transition is asked
// about on each change of the canvas store (RouteBook: a few times per edit, for every transition
// of a large program), so the table says what changed since the one before, and a transition whose
// states did not move and near which nothing changed keeps its answer without looking (the same
// array: nothing re-renders).
import { overlaps, routeReach, type Lane, type Rect } from './edgeRoute';

export type StateRect = Rect & { id: string };

export type RectTable = {
  /** Sorted by left edge. */
  rects: StateRect[];
  byId: Map<string, StateRect>;
  /** The widest rectangle: how far left of a reach one that overlaps it can start. */
  widest: number;
  /** Counts the tables that differed from the one before. */
  version: number;
  /** The rectangles that came, went or changed since version − 1 (as they were and as they are); null when too many to test. */
  changed: StateRect[] | null;
  changedIds: Set<string>;
};

/** More changes than this and every transition looks again (cheaper than testing each against them all). */
const MAX_TESTED_CHANGES = 32;

const same = (a: StateRect, b: StateRect) => a.x === b.x && a.y === b.y && a.width === b.width && a.height === b.height;

/** The table of `rects` (any order); `prev` itself when nothing differs from it. */
export function nextTable(prev: RectTable | null, rects: StateRect[]): RectTable {
  const changed: StateRect[] = [];
  const changedIds = new Set<string>();
  let kept = 0;
  for (const r of rects) {
    const was = prev?.byId.get(r.id);
    if (was && same(was, r)) kept++;
    else {
      changed.push(r);
      changedIds.add(r.id);
      if (was) changed.push(was);
    }
  }
  if (prev && changed.length === 0 && kept === prev.byId.size) return prev;
  const byId = new Map(rects.map((r) => [r.id, r]));
  for (const [id, was] of prev?.byId ?? []) {
    if (byId.has(id)) continue;
    changed.push(was);
    changedIds.add(id);
  }
  return {
    rects: [...rects].sort((a, b) => a.x - b.x),
    byId,
    widest: rects.reduce((w, r) => Math.max(w, r.width), 0),
    version: (prev?.version ?? 0) + 1,
    changed: prev && changed.length <= MAX_TESTED_CHANGES ? changed : null,
    changedIds,
  };
}

/** The index of the first rectangle whose left edge is at or right of `x` (binary search). */
function firstFrom(rects: StateRect[], x: number): number {
  let [lo, hi] = [0, rects.length];
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (rects[mid].x < x) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** A transition's last answer: for which table version, its reach, and the numbers. */
export type EdgeCache = { version: number; reach: Rect | null; rows: number[] };

export const emptyEdgeCache = (): EdgeCache => ({ version: -1, reach: null, rows: [] });

/**
 * The transition's two states and the others in its reach, as numbers (x, y, width, height each);
 * [] while one of its states is missing. A state not measured yet (just added) is no obstacle until
 * it is: one re-route, not two.
 */
export function edgeRows(t: RectTable, cache: EdgeCache, source: string, target: string, lane: Lane): number[] {
  if (cache.version === t.version) return cache.rows;
  const untouched =
    cache.version === t.version - 1 &&
    t.changed !== null &&
    !t.changedIds.has(source) &&
    !t.changedIds.has(target) &&
    (cache.reach === null || !t.changed.some((r) => overlaps(r, cache.reach!)));
  cache.version = t.version;
  if (untouched) return cache.rows;
  const [from, to] = [t.byId.get(source), t.byId.get(target)];
  if (!from || !to) return Object.assign(cache, { reach: null, rows: [] }).rows;
  const rows = [from.x, from.y, from.width, from.height, to.x, to.y, to.width, to.height];
  const reach = routeReach(from, to, lane);
  // only rectangles starting within [reach.x - widest, reach right edge) can overlap it
  for (let i = firstFrom(t.rects, reach.x - t.widest); i < t.rects.length && t.rects[i].x < reach.x + reach.width; i++) {
    const r = t.rects[i];
    if (r.id !== source && r.id !== target && r.width > 0 && overlaps(r, reach)) rows.push(r.x, r.y, r.width, r.height);
  }
  return Object.assign(cache, { reach, rows }).rows;
}

/** Two arrays of the same numbers (a plain loop: it runs on every change of the canvas store). */
export function sameNumbers(a: number[], b: number[]): boolean {
  if (a === b) return true;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
