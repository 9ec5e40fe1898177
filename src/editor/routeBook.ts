// Every transition's route on the canvas, brought up to date on each change of React Flow's store.
// The rectangles of the states come from the store as one table (edgeGeometry), and a transition
// whose states did not move and near which nothing changed keeps its answer without looking; one
// routed again to the same path keeps its route object too: its path and label do not re-render.
// One book serves all the transitions (TransitionLayer), one store subscription for them all.
import type { ReactFlowState } from '@xyflow/react';
import { estimateLabelWidth, LABEL_HEIGHT } from '../program/layout';
import type { Transition } from '../program/types';
import { edgeRows, emptyEdgeCache, nextTable, sameNumbers, type EdgeCache, type RectTable, type StateRect } from './edgeGeometry';
import { nodeRect } from './canvasView';
import { routeCrosses, routeEdge, type Lane, type Rect, type Route } from './edgeRoute';

/** What a route is made from in React Flow's store: the states' positions and measured sizes. */
export type CanvasNodes = Pick<ReactFlowState, 'nodeLookup'>;

type Entry = { from: string; to: string; lane: Lane; cache: EdgeCache; rows: number[] | null; route: Route | null };

const sameLane = (a: Lane, b: Lane) => a.index === b.index && a.count === b.count && a.forward === b.forward && a.widestLabel === b.widestLabel;

const rectAt = (v: number[], i: number): Rect => ({ x: v[4 * i], y: v[4 * i + 1], width: v[4 * i + 2], height: v[4 * i + 3] });

/** The route of a transition from its rows (its two states, then the others in its reach); null while a state is missing. */
export function routeOfRows(rows: number[], lane: Lane): Route | null {
  if (rows.length === 0) return null;
  const others: Rect[] = [];
  for (let i = 2; i < rows.length / 4; i++) others.push(rectAt(rows, i));
  return routeEdge(rectAt(rows, 0), rectAt(rows, 1), lane, { width: estimateLabelWidth(lane.widestLabel), height: LABEL_HEIGHT }, others);
}

/**
 * The states that appeared on the canvas from `prev` to `next` (or got their first measured size),
 * when nothing else changed; null when a state moved, changed size or went away.
 */
function addedRects(prev: RectTable, next: RectTable): StateRect[] | null {
  if (next.changed === null) return null;
  const added: StateRect[] = [];
  for (const id of next.changedIds) {
    const [was, now] = [prev.byId.get(id), next.byId.get(id)];
    if (!now || (was && was.width > 0)) return null;
    if (now.width > 0) added.push(now);
  }
  return added;
}

/**
 * Whether a transition keeps its route when only the `added` states came: none is one of its own
 * and its route runs through none. Obstacles only came, so every try `routeEdge` refused before it
 * refuses still, and the one it chose is still clear: it would choose it again.
 */
const keepsRoute = (e: Entry, added: StateRect[]) => added.every((r) => r.id !== e.from && r.id !== e.to) && !routeCrosses(e.route!, added);

export class RouteBook {
  private entries = new Map<string, Entry>();
  private state: CanvasNodes | null = null;
  private table: RectTable | null = null;
  /** Counts the updates that changed a route: what a subscriber compares. */
  private revision = 0;

  /** The transitions to route and their lanes: others are forgotten, one whose states or lane changed is routed anew. */
  setTransitions(transitions: readonly Transition[], lanes: Readonly<Record<string, Lane>>): void {
    if (this.entries.size > transitions.length || transitions.some((t) => !this.entries.has(t.id))) {
      const ids = new Set(transitions.map((t) => t.id));
      for (const id of this.entries.keys()) if (!ids.has(id)) this.entries.delete(id);
    }
    for (const t of transitions) {
      const lane = lanes[t.id];
      const e = this.entries.get(t.id);
      if (e && e.from === t.from && e.to === t.to && sameLane(e.lane, lane)) continue;
      this.entries.set(t.id, { from: t.from, to: t.to, lane, cache: emptyEdgeCache(), rows: null, route: null });
    }
  }

  /** Brings every route up to date with the store state `s`; returns the revision (it changes when a route did). */
  update(s: CanvasNodes): number {
    const prev = this.table;
    const table = this.tableOf(s);
    const added = prev && table !== prev ? addedRects(prev, table) : null;
    let changed = false;
    for (const e of this.entries.values()) {
      if (added && e.route && e.cache.version === prev!.version && keepsRoute(e, added)) {
        e.cache.version = table.version;
        continue;
      }
      const rows = edgeRows(table, e.cache, e.from, e.to, e.lane);
      if (rows === e.rows) continue;
      const same = e.rows !== null && sameNumbers(rows, e.rows);
      e.rows = rows;
      if (same) continue;
      const route = routeOfRows(rows, e.lane);
      // a state that came near without getting in the way leaves the route as it was: nothing re-renders
      if (route && e.route && route.path === e.route.path && route.labelX === e.route.labelX && route.labelY === e.route.labelY) continue;
      e.route = route;
      changed = true;
    }
    if (changed) this.revision++;
    return this.revision;
  }

  /** The transition's route as of the last update; null while one of its states is not on the canvas. */
  route(id: string): Route | null {
    return this.entries.get(id)?.route ?? null;
  }

  /** The rectangles of the transition's two states as of the last update (none while one is missing). */
  ends(id: string): Rect[] {
    const rows = this.entries.get(id)?.rows;
    return rows && rows.length >= 8 ? [rectAt(rows, 0), rectAt(rows, 1)] : [];
  }

  private tableOf(s: CanvasNodes): RectTable {
    if (this.state === s && this.table) return this.table;
    const rects = Array.from(s.nodeLookup.values(), nodeRect);
    this.state = s;
    this.table = nextTable(this.table, rects);
    return this.table;
  }
}
