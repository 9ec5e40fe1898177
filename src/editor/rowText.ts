// Which states' rows carry their text: those within reach of the view while the zoom leaves text
// legible (StateCanvas's LEGIBLE_ZOOM). Elsewhere a property row is only its colour bar, with its
// name, target and weight in its accessible name and tooltip: in a 200-state program that spares
// the page some 14 000 DOM nodes to lay out, style and collect on every edit, and zooming in makes
// text for the states in view, not for all. A state's size does not depend on it (a fixed width,
// rows of one height), so nothing moves when its text comes or goes.
import { useCallback, useSyncExternalStore } from 'react';
import type { ReactFlowState } from '@xyflow/react';

/** How far beyond the view (in views) a state still has its text: it is there before it is panned in. */
const REACH = 0.1;

let withText = new Set<string>();
const listeners = new Map<string, Set<() => void>>();

/** The states in reach of React Flow's view `s` at a zoom of at least `legible`; the last set when unchanged. */
export function statesInReach(s: ReactFlowState, legible: number): Set<string> {
  const [tx, ty, zoom] = s.transform;
  const next = new Set<string>();
  if (zoom >= legible && s.width > 0 && s.height > 0) {
    const [w, h] = [s.width / zoom, s.height / zoom];
    const view = { left: -tx / zoom - REACH * w, top: -ty / zoom - REACH * h, right: -tx / zoom + (1 + REACH) * w, bottom: -ty / zoom + (1 + REACH) * h };
    for (const n of s.nodeLookup.values()) {
      const { x, y } = n.internals.positionAbsolute;
      const [nw, nh] = [n.measured.width ?? 0, n.measured.height ?? 0];
      if (x <= view.right && x + nw >= view.left && y <= view.bottom && y + nh >= view.top) next.add(n.id);
    }
  }
  return next;
}

/** Gives text to the states of `ids` and takes it from the others; re-renders only the states that change. */
export function showTextFor(ids: Set<string>): void {
  const was = withText;
  if (ids.size === was.size && [...ids].every((id) => was.has(id))) return;
  withText = ids;
  for (const id of new Set([...ids, ...was])) if (ids.has(id) !== was.has(id)) listeners.get(id)?.forEach((l) => l());
}

/** Whether the state's rows carry their text. */
export function useRowText(stateId: string): boolean {
  const subscribe = useCallback(
    (listener: () => void) => {
      const set = listeners.get(stateId) ?? new Set();
      listeners.set(stateId, set.add(listener));
      return () => void (set.delete(listener), set.size === 0 && listeners.delete(stateId));
    },
    [stateId],
  );
  return useSyncExternalStore(subscribe, () => withText.has(stateId));
}
