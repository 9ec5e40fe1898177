// Where a transition is drawn: from border to border of its two states (whichever sides face each
// other), and, when several transitions join the same two states (Idle ⇄ Greet), bent apart into
// lanes far enough that their labels, drawn at the middle of each curve, never overlap. Pure.
import type { Transition } from '../program/types';

export type Rect = { x: number; y: number; width: number; height: number };
type Point = { x: number; y: number };

/** A transition's lane among the transitions joining the same two states (either direction). */
export type Lane = {
  index: number;
  count: number;
  /** drawn from the pair's first state to its second */
  forward: boolean;
  /** the longest label text of the lanes: it sets how far apart they are drawn */
  widestLabel: string;
};

const pairKey = (a: string, b: string) => (a < b ? `${a}\u0000${b}` : `${b}\u0000${a}`);

export function edgeLanes(transitions: Transition[], label: (t: Transition) => string): Record<string, Lane> {
  const groups = new Map<string, Transition[]>();
  for (const t of transitions) {
    const key = pairKey(t.from, t.to);
    groups.set(key, [...(groups.get(key) ?? []), t]);
  }
  const lanes: Record<string, Lane> = {};
  for (const group of groups.values()) {
    const widestLabel = group.map(label).reduce((a, b) => (b.length > a.length ? b : a), '');
    group.forEach((t, index) => (lanes[t.id] = { index, count: group.length, forward: t.from <= t.to, widestLabel }));
  }
  return lanes;
}

const center = (r: Rect): Point => ({ x: r.x + r.width / 2, y: r.y + r.height / 2 });

/** Where the ray from the centre of `r` toward `p` leaves `r` (with `gap` px to spare). */
export function borderPoint(r: Rect, p: Point, gap = 0): Point {
  const c = center(r);
  const dx = p.x - c.x;
  const dy = p.y - c.y;
  if (dx === 0 && dy === 0) return c;
  const hw = r.width / 2 + gap;
  const hh = r.height / 2 + gap;
  const s = Math.min(dx === 0 ? Infinity : hw / Math.abs(dx), dy === 0 ? Infinity : hh / Math.abs(dy));
  return { x: c.x + dx * s, y: c.y + dy * s };
}

/**
 * The distance between neighbouring lanes, measured across the line joining the two states, so that
 * two labels of `label` size centred one lane apart do not overlap (plus a margin): across a
 * horizontal line a label's height is enough, across a vertical one it takes its width.
 */
export function laneSpacing(normal: Point, label: { width: number; height: number }, margin = 8): number {
  const byX = Math.abs(normal.x) < 1e-6 ? Infinity : label.width / Math.abs(normal.x);
  const byY = Math.abs(normal.y) < 1e-6 ? Infinity : label.height / Math.abs(normal.y);
  return Math.min(byX, byY) + margin;
}

export type Route = { path: string; labelX: number; labelY: number; source: Point; target: Point };

/**
 * The route of one transition from `from` to `to`. With one lane it is a straight line between the
 * facing borders; with more, a quadratic curve whose middle sits `offset` px off that line (its
 * control point twice as far), lanes centred on the line.
 */
export function routeEdge(from: Rect, to: Rect, lane: Lane, label: { width: number; height: number }): Route {
  const a = center(from);
  const b = center(to);
  // the pair's own frame, so both directions agree which side is which
  const [p, q] = lane.forward ? [a, b] : [b, a];
  const len = Math.hypot(q.x - p.x, q.y - p.y) || 1;
  const normal = { x: -(q.y - p.y) / len, y: (q.x - p.x) / len };
  const offset = lane.count > 1 ? (lane.index - (lane.count - 1) / 2) * laneSpacing(normal, label) : 0;
  const mid = { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
  const control = { x: mid.x + normal.x * offset * 2, y: mid.y + normal.y * offset * 2 };
  const aim = offset === 0 ? [b, a] : [control, control];
  const source = borderPoint(from, aim[0]);
  const target = borderPoint(to, aim[1], 2); // 2 px short, so the arrow head touches the border
  if (offset === 0) {
    return { path: `M ${source.x},${source.y} L ${target.x},${target.y}`, labelX: (source.x + target.x) / 2, labelY: (source.y + target.y) / 2, source, target };
  }
  // the curve's middle (t = ½) is where the label goes
  const labelX = 0.25 * source.x + 0.5 * control.x + 0.25 * target.x;
  const labelY = 0.25 * source.y + 0.5 * control.y + 0.25 * target.y;
  return { path: `M ${source.x},${source.y} Q ${control.x},${control.y} ${target.x},${target.y}`, labelX, labelY, source, target };
}
