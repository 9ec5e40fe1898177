// The rectangles of the states a transition may have to route round: every state but its own two
// that lies within its route's reach (`routeReach`). A transition re-renders when one of those
// moves, changes size, comes or goes, not when a state elsewhere on the canvas does: adding a state
// to a large program re-routes the transitions near it only.
import { useStore, type ReactFlowState } from '@xyflow/react';
import { useCallback, useMemo } from 'react';
import { overlaps, type Rect } from './edgeRoute';

/** The rectangles inside `reach` but those of `source` and `target`, as a string that changes exactly when one of them does. */
function nearKey(s: ReactFlowState, source: string, target: string, reach: Rect): string {
  const rows: number[] = [];
  for (const n of s.nodeLookup.values()) {
    if (n.id === source || n.id === target) continue;
    const { x, y } = n.internals.positionAbsolute;
    const r = { x, y, width: n.measured.width ?? 0, height: n.measured.height ?? 0 };
    if (overlaps(r, reach)) rows.push(r.x, r.y, r.width, r.height);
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
