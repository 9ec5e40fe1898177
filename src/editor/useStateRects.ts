// The rectangles of the states a transition may have to route round: every state but its own two
// that lies within its route's reach (`routeReach`). A transition re-renders when one of those
// moves, changes size, comes or goes, not when a state elsewhere on the canvas does: adding a state
// to a large program re-routes the transitions near it only.
import { useStore, type ReactFlowState } from '@xyflow/react';
import { useCallback, useMemo } from 'react';
import { overlaps, type Rect } from './edgeRoute';

type StateRect = Rect & { id: string };

/** Every state's id and rectangle, read once per canvas store state (every transition's selector runs on each change). */
let table: { state: ReactFlowState | null; rects: StateRect[] } = { state: null, rects: [] };

function rectTable(s: ReactFlowState): StateRect[] {
  if (table.state !== s) {
    const rects: StateRect[] = [];
    for (const n of s.nodeLookup.values()) {
      const { x, y } = n.internals.positionAbsolute;
      rects.push({ id: n.id, x, y, width: n.measured.width ?? 0, height: n.measured.height ?? 0 });
    }
    table = { state: s, rects };
  }
  return table.rects;
}

/** The rectangles inside `reach` but those of `source` and `target`, as a string that changes exactly when one of them does. */
function nearKey(s: ReactFlowState, source: string, target: string, reach: Rect): string {
  const rows: number[] = [];
  for (const r of rectTable(s)) if (r.id !== source && r.id !== target && overlaps(r, reach)) rows.push(r.x, r.y, r.width, r.height);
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
