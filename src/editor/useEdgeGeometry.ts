// A transition's geometry on the canvas, from React Flow's store: its two states' rectangles and
// those of the states its route may have to go round (edgeGeometry). A transition re-renders when
// one of those moves, changes size, comes or goes, not when a state elsewhere on the canvas does.
import { useStore, type ReactFlowState } from '@xyflow/react';
import { useMemo } from 'react';
import { edgeRows, emptyEdgeCache, nextTable, sameNumbers, type RectTable, type StateRect } from './edgeGeometry';
import type { Lane, Rect } from './edgeRoute';

/** The table of the store state last asked about (built once per state, for every transition). */
let last: { state: ReactFlowState | null; table: RectTable | null } = { state: null, table: null };

function tableOf(s: ReactFlowState): RectTable {
  if (last.state !== s || !last.table) {
    const rects: StateRect[] = [];
    for (const n of s.nodeLookup.values()) {
      const { x, y } = n.internals.positionAbsolute;
      rects.push({ id: n.id, x, y, width: n.measured.width ?? 0, height: n.measured.height ?? 0 });
    }
    last = { state: s, table: nextTable(last.table, rects) };
  }
  return last.table!;
}

const rectAt = (v: number[], i: number): Rect => ({ x: v[4 * i], y: v[4 * i + 1], width: v[4 * i + 2], height: v[4 * i + 3] });

/** Where a transition's states are and the other states its route may have to go round. */
export function useEdgeGeometry(source: string, target: string, lane: Lane): { from: Rect; to: Rect; others: Rect[] } | null {
  const { index, count, forward, widestLabel } = lane;
  const selector = useMemo(() => {
    const cache = emptyEdgeCache();
    const l = { index, count, forward, widestLabel };
    return (s: ReactFlowState) => edgeRows(tableOf(s), cache, source, target, l);
  }, [source, target, index, count, forward, widestLabel]);
  const rows = useStore(selector, sameNumbers);
  return useMemo(
    () =>
      rows.length ? { from: rectAt(rows, 0), to: rectAt(rows, 1), others: Array.from({ length: rows.length / 4 - 2 }, (_, i) => rectAt(rows, i + 2)) } : null,
    [rows],
  );
}
