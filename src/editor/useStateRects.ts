// The rectangles of the states a transition may have to route round: every state but its own two
// that lies within its route's reach (`routeReach`). A transition re-renders when one of those
// moves, changes size, comes or goes, not when a state elsewhere on the canvas does: adding a state
// to a large program re-routes the transitions near it only.
import { useStore, type ReactFlowState } from '@xyflow/react';
import { useCallback, useMemo } from 'react';
import type { Rect } from './edgeRoute';

/** Every state's id and rectangle, read once per canvas store state (every transition's selector runs on each change). */
let table: { state: ReactFlowState | null; ids: string[]; rects: Float64Array } = { state: null, ids: [], rects: new Float64Array() };

function rectTable(s: ReactFlowState) {
  if (table.state === s) return table;
  const ids: string[] = [];
  const rects = new Float64Array(4 * s.nodeLookup.size);
  for (const n of s.nodeLookup.values()) {
    const i = ids.length;
    ids.push(n.id);
    rects.set([n.internals.positionAbsolute.x, n.internals.positionAbsolute.y, n.measured.width ?? 0, n.measured.height ?? 0], 4 * i);
  }
  table = { state: s, ids, rects };
  return table;
}

/** The rectangles inside `reach` but those of `source` and `target`, as a string that changes exactly when one of them does. */
function nearKey(s: ReactFlowState, source: string, target: string, reach: Rect): string {
  const { ids, rects } = rectTable(s);
  const rows: number[] = [];
  for (let i = 0; i < ids.length; i++) {
    const [x, y, width, height] = [rects[4 * i], rects[4 * i + 1], rects[4 * i + 2], rects[4 * i + 3]];
    if (x < reach.x + reach.width && x + width > reach.x && y < reach.y + reach.height && y + height > reach.y && ids[i] !== source && ids[i] !== target)
      rows.push(x, y, width, height);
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
