// The rectangles of the states a transition may have to route round: every state but its own two
// that lies within its route's reach (`routeReach`). A transition re-renders when one of those
// moves, changes size, comes or goes, not when a state elsewhere on the canvas does: adding a state
// to a large program re-routes the transitions near it only.
import { useStore, type ReactFlowState } from '@xyflow/react';
import { useCallback, useMemo } from 'react';
import { overlaps, type Rect } from './edgeRoute';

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

/** The rectangles inside `reach` but those of `source` and `target`, as a string that changes exactly when one of them does. */
function nearKey(s: ReactFlowState, source: string, target: string, reach: Rect): string {
  const { rects, widest } = rectTable(s);
  const rows: number[] = [];
  // only rectangles starting within [reach.x - widest, reach right edge) can overlap it
  for (let i = firstFrom(rects, reach.x - widest); i < rects.length && rects[i].x < reach.x + reach.width; i++) {
    const r = rects[i];
    if (r.id !== source && r.id !== target && overlaps(r, reach)) rows.push(r.x, r.y, r.width, r.height);
  }
  return rows.join(',');
}

export function useStateRectsNear(source: string, target: string, reach: Rect | null): Rect[] {
  const [x, y, width, height] = reach ? [reach.x, reach.y, reach.width, reach.height] : [0, 0, 0, 0];
  const key = useStore(
    useCallback((s: ReactFlowState) => (width > 0 ? nearKey(s, source, target, { x, y, width, height }) : ''), [source, target, x, y, width, height]),
  );
  return useMemo(() => {
    const v = key ? key.split(',').map(Number) : [];
    return Array.from({ length: v.length / 4 }, (_, i) => ({ x: v[4 * i], y: v[4 * i + 1], width: v[4 * i + 2], height: v[4 * i + 3] }));
  }, [key]);
}
