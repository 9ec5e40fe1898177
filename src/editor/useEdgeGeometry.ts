// A transition's geometry on the canvas: the rectangles of its two states and of every other state
// within its route's reach (`routeReach`), which the route may have to go round. A transition
// re-renders when one of those moves, changes size, comes or goes, not when a state elsewhere on
// the canvas does: adding a state to a large program re-routes the transitions near it only.
import { useStore, type InternalNode, type ReactFlowState } from '@xyflow/react';
import { useCallback, useMemo } from 'react';
import { overlaps, routeReach, type Lane, type Rect } from './edgeRoute';

type StateRect = Rect & { id: string };

/**
 * Every state's id and rectangle, sorted by left edge, read once per canvas store state (every
 * transition's selector runs on each change); `widest` bounds how far left of a reach a rectangle
 * that overlaps it can start.
 */
let table: { state: ReactFlowState | null; rects: StateRect[]; widest: number } = { state: null, rects: [], widest: 0 };

function rectTable(s: ReactFlowState): typeof table {
  if (table.state !== s) {
    const rects: StateRect[] = [];
    let widest = 0;
    for (const n of s.nodeLookup.values()) {
      const { x, y } = n.internals.positionAbsolute;
      const width = n.measured.width ?? 0;
      rects.push({ id: n.id, x, y, width, height: n.measured.height ?? 0 });
      widest = Math.max(widest, width);
    }
    rects.sort((a, b) => a.x - b.x);
    table = { state: s, rects, widest };
  }
  return table;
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

/** The rectangles inside `reach` but those of `source` and `target`, as numbers (x, y, width, height each). */
function nearRows(rects: StateRect[], widest: number, source: string, target: string, reach: Rect, rows: number[]) {
  // only rectangles starting within [reach.x - widest, reach right edge) can overlap it
  for (let i = firstFrom(rects, reach.x - widest); i < rects.length && rects[i].x < reach.x + reach.width; i++) {
    const r = rects[i];
    // a state not measured yet (just added) is no obstacle until it is: one re-route, not two
    if (r.id !== source && r.id !== target && r.width > 0 && overlaps(r, reach)) rows.push(r.x, r.y, r.width, r.height);
  }
}

/**
 * A transition's two states and the others in its reach, as numbers (x, y, width, height each):
 * compared number by number (`sameNumbers`), never joined into a string (formatting the numbers
 * was most of the cost, with every transition's selector run on each change of the store).
 */
function geometryRows(s: ReactFlowState, source: string, target: string, lane: Lane): number[] {
  const from = rectOfNode(s.nodeLookup.get(source));
  const to = rectOfNode(s.nodeLookup.get(target));
  if (!from || !to) return [];
  const rows = [from.x, from.y, from.width, from.height, to.x, to.y, to.width, to.height];
  const { rects, widest } = rectTable(s);
  nearRows(rects, widest, source, target, routeReach(from, to, lane), rows);
  return rows;
}

const sameNumbers = (a: number[], b: number[]) => a.length === b.length && a.every((v, i) => v === b[i]);

function rectOfNode(node: InternalNode | undefined): Rect | null {
  if (!node) return null;
  const { x, y } = node.internals.positionAbsolute;
  return { x, y, width: node.measured.width ?? 0, height: node.measured.height ?? 0 };
}

const rectAt = (v: number[], i: number): Rect => ({ x: v[4 * i], y: v[4 * i + 1], width: v[4 * i + 2], height: v[4 * i + 3] });

/**
 * Where a transition's states are and the other states its route may have to go round: one
 * subscription per transition (React Flow runs every subscriber's selector on each change of its
 * store, hundreds in a large program), re-rendering it only when one of those rectangles changes.
 */
export function useEdgeGeometry(source: string, target: string, lane: Lane): { from: Rect; to: Rect; others: Rect[] } | null {
  const { index, count, forward, widestLabel } = lane;
  const rows = useStore(
    useCallback(
      (s: ReactFlowState) => geometryRows(s, source, target, { index, count, forward, widestLabel }),
      [source, target, index, count, forward, widestLabel],
    ),
    sameNumbers,
  );
  return useMemo(
    () =>
      rows.length ? { from: rectAt(rows, 0), to: rectAt(rows, 1), others: Array.from({ length: rows.length / 4 - 2 }, (_, i) => rectAt(rows, i + 2)) } : null,
    [rows],
  );
}
