// The rectangles of every state on the canvas but `source` and `target` (what a transition between
// those two must not run through). Re-renders only when a state moves or changes size.
//
// Every transition reads the same list: it is built once per canvas store state (the selector runs
// once per transition on each store change, with the same state object) and parsed once per change,
// so a program of N states and N transitions costs O(N) per change, not O(N²).
import { useStore, type ReactFlowState } from '@xyflow/react';
import { useMemo } from 'react';
import type { Rect } from './edgeRoute';

type StateRect = Rect & { id: string };

let keyed: { state: ReactFlowState | null; key: string } = { state: null, key: '' };
let parsed: { key: string; rects: StateRect[] } = { key: '', rects: [] };

/** Every state's id and rectangle, as one string that changes exactly when one of them does. */
function rectsKey(s: ReactFlowState): string {
  if (keyed.state === s) return keyed.key;
  const parts: string[] = [];
  for (const n of s.nodeLookup.values()) {
    const { x, y } = n.internals.positionAbsolute;
    parts.push(JSON.stringify([n.id, x, y, n.measured.width ?? 0, n.measured.height ?? 0]));
  }
  keyed = { state: s, key: `[${parts.join(',')}]` };
  return keyed.key;
}

function rectsOf(key: string): StateRect[] {
  if (parsed.key !== key) {
    const rows = JSON.parse(key) as [string, number, number, number, number][];
    parsed = { key, rects: rows.map(([id, x, y, width, height]) => ({ id, x, y, width, height })) };
  }
  return parsed.rects;
}

export function useOtherStateRects(source: string, target: string): Rect[] {
  const key = useStore(rectsKey);
  return useMemo(() => rectsOf(key).filter((r) => r.id !== source && r.id !== target), [key, source, target]);
}
