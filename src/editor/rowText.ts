// Which states' rows carry their text: those within reach of the view while the zoom leaves text
// legible (StateCanvas's LEGIBLE_ZOOM). Elsewhere a property row is only its colour bar, with its
// name, target and weight in its accessible name and tooltip: in a 200-state program that spares
// the page some 14 000 DOM nodes to lay out, style and collect on every edit, and zooming in makes
// text for the states in view, not for all, a few states a frame. States panned away keep it, up to
// a few dozen, so that panning back makes nothing again. A state's size does not depend
// on it (a fixed width, rows of one height), so nothing moves when its text comes or goes.
import { useCallback, useSyncExternalStore } from 'react';
import type { ReactFlowState } from '@xyflow/react';
import { nodeRect, viewRect } from './canvasView';
import { overlaps } from './edgeRoute';

/** How far beyond the view (in views) a state still has its text: it is there before it is panned in. */
const REACH = 0.1;

let withText = new Set<string>();
const listeners = new Map<string, Set<() => void>>();

/** The states in reach of React Flow's view `s` at a zoom of at least `legible` (none below it). */
export function statesInReach(s: ReactFlowState, legible: number): Set<string> {
  const next = new Set<string>();
  if (s.transform[2] < legible || s.width <= 0 || s.height <= 0) return next;
  const view = viewRect(s);
  const reach = { x: view.x - REACH * view.width, y: view.y - REACH * view.height, width: (1 + 2 * REACH) * view.width, height: (1 + 2 * REACH) * view.height };
  for (const n of s.nodeLookup.values()) if (overlaps(reach, nodeRect(n))) next.add(n.id);
  return next;
}

/** The most states given their text in one frame: zooming in on a large program spreads it over a few. */
const ADDED_PER_FRAME = 16;
/**
 * States out of reach keep their text while no more than this many states have it, those that got it
 * first giving it up first: a jump to a new state and back, or a pan to and fro, neither takes text
 * from the states left nor makes it again (taking it was some 5 ms of DOM removal per jump at 100 %).
 */
const KEPT_WITH_TEXT = 64;

let wanted = withText;
let stepping = false;

/**
 * Gives text to the states of `ids` (ADDED_PER_FRAME a frame) and keeps it on others up to
 * KEPT_WITH_TEXT states in all; none keeps it when `ids` is empty (below the legible zoom). Re-renders
 * only the states that change.
 */
export function showTextFor(ids: Set<string>): void {
  wanted = ids;
  step();
}

function step() {
  const coming: string[] = [];
  let more = false;
  for (const id of wanted) {
    if (withText.has(id)) continue;
    if (coming.length < ADDED_PER_FRAME) coming.push(id);
    else more = true;
  }
  const leaving = [...withText].filter((id) => !wanted.has(id)); // those that got their text first, first
  const over = wanted.size === 0 ? leaving.length : withText.size + coming.length - KEPT_WITH_TEXT;
  const dropped = new Set(leaving.slice(0, Math.max(0, over)));
  if (dropped.size === 0 && coming.length === 0) return;
  withText = new Set([...[...withText].filter((id) => !dropped.has(id)), ...coming]);
  for (const id of [...dropped, ...coming]) listeners.get(id)?.forEach((l) => l());
  if (more && !stepping) {
    stepping = true;
    requestAnimationFrame(() => ((stepping = false), step()));
  }
}

/** Calls `listener` when the state's rows gain or lose their text; returns the unsubscribe. */
export function subscribeRowText(stateId: string, listener: () => void): () => void {
  const set = listeners.get(stateId) ?? new Set();
  listeners.set(stateId, set.add(listener));
  return () => void (set.delete(listener), set.size === 0 && listeners.delete(stateId));
}

export const hasRowText = (stateId: string): boolean => withText.has(stateId);

/** Whether the state's rows carry their text. */
export function useRowText(stateId: string): boolean {
  const subscribe = useCallback((listener: () => void) => subscribeRowText(stateId, listener), [stateId]);
  return useSyncExternalStore(subscribe, () => hasRowText(stateId));
}
