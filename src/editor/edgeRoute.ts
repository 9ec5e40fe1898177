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

/** Px between the middles of neighbouring lanes' curves, across the line joining their states. */
export const LANE_GAP = 30;

/**
 * How far apart along the line joining two states (`dir`, unit; `normal` across it) the labels of
 * neighbouring lanes go, so that two labels of `label` size, `across` px apart across the line, do
 * not overlap (with `margin`): 0 across a horizontal line (the lanes are far enough apart already);
 * across a steep one the labels step along it, one above the other. Signed in the pair's frame.
 */
export function labelStep(dir: Point, normal: Point, label: { width: number; height: number }, across = LANE_GAP, margin = 6): number {
  const needX = label.width + margin;
  const needY = label.height + margin;
  if (Math.abs(across * normal.x) >= needX || Math.abs(across * normal.y) >= needY) return 0;
  const byY = Math.abs(dir.y) < 1e-6 ? Infinity : (needY - Math.abs(across * normal.y)) / Math.abs(dir.y);
  const byX = Math.abs(dir.x) < 1e-6 ? Infinity : (needX - Math.abs(across * normal.x)) / Math.abs(dir.x);
  // step the way that adds to the separation the lanes already have
  return byY <= byX ? byY * (normal.y * dir.y < 0 ? -1 : 1) : byX * (normal.x * dir.x < 0 ? -1 : 1);
}

export type Route = {
  path: string;
  labelX: number;
  labelY: number;
  source: Point;
  target: Point;
  /** The curve's control point; null for a straight line. */
  control: Point | null;
};

const dot = (a: Point, b: Point) => a.x * b.x + a.y * b.y;

const bezier = (s: Point, c: Point, e: Point, t: number): Point => {
  const u = 1 - t;
  return { x: u * u * s.x + 2 * u * t * c.x + t * t * e.x, y: u * u * s.y + 2 * u * t * c.y + t * t * e.y };
};

/**
 * True when the curve (straight when `control` is null) passes through one of `obstacles` (grown by
 * `gap`), by 23 points along it. It runs for every try of every re-routed transition (an add in a
 * large program re-routes some 60 of them, each against the 60 states in its reach), so it
 * allocates nothing and tests the points only against the obstacles that reach the curve's box.
 */
export function crosses(source: Point, control: Point | null, target: Point, obstacles: Rect[], gap = CLEARANCE): boolean {
  const cx = control ? control.x : (source.x + target.x) / 2;
  const cy = control ? control.y : (source.y + target.y) / 2;
  // the curve stays inside the box of its ends and control point
  const left = Math.min(source.x, cx, target.x);
  const right = Math.max(source.x, cx, target.x);
  const top = Math.min(source.y, cy, target.y);
  const bottom = Math.max(source.y, cy, target.y);
  for (let k = 0; k < obstacles.length; k++) {
    const r = obstacles[k];
    const x0 = r.x - gap;
    const x1 = r.x + r.width + gap;
    const y0 = r.y - gap;
    const y1 = r.y + r.height + gap;
    if (x1 <= left || x0 >= right || y1 <= top || y0 >= bottom) continue;
    for (let i = 1; i < 24; i++) {
      const t = i / 24;
      const u = 1 - t;
      const x = u * u * source.x + 2 * u * t * cx + t * t * target.x;
      const y = u * u * source.y + 2 * u * t * cy + t * t * target.y;
      if (x > x0 && x < x1 && y > y0 && y < y1) return true;
    }
  }
  return false;
}

/** Extra bends tried, in px off the line, when the plain route runs through another state. */
const DETOURS = [1, -1, 2, -2, 3, -3, 4, -4, 6, -6, 8, -8].map((k) => k * 40);
const WIDEST_DETOUR = Math.max(...DETOURS);
/** Px an obstacle must keep from the curve (`crosses`). */
const CLEARANCE = 6;

/**
 * The box any route between `from` and `to` with a bend up to `offset` px stays in: a quadratic
 * curve stays inside the triangle of its ends and control point (at most 2·offset off the line), so
 * rectangles outside this box grown by the clearance cannot be crossed.
 */
function reach(from: Rect, to: Rect, offset: number): Rect {
  const grow = 2 * offset + CLEARANCE;
  const x = Math.min(from.x, to.x) - grow;
  const y = Math.min(from.y, to.y) - grow;
  return { x, y, width: Math.max(from.x + from.width, to.x + to.width) + grow - x, height: Math.max(from.y + from.height, to.y + to.height) + grow - y };
}

/** True when `a` and `b` overlap once `a` is grown by `gap` on every side. */
export function overlaps(a: Rect, b: Rect, gap = 0): boolean {
  return a.x - gap < b.x + b.width && b.x < a.x + a.width + gap && a.y - gap < b.y + b.height && b.y < a.y + a.height + gap;
}

/** A lane's place among its pair's lanes, centred on the line joining the states: …, -1, 0, 1, … (or halves). */
const centredIndex = (lane: Lane) => (lane.count > 1 ? lane.index - (lane.count - 1) / 2 : 0);

/** Where the states a transition's route may have to go round can be: only those inside matter to `routeEdge`. */
export function routeReach(from: Rect, to: Rect, lane: Lane): Rect {
  return reach(from, to, Math.abs(centredIndex(lane) * LANE_GAP) + WIDEST_DETOUR);
}

/**
 * The route of one transition from `from` to `to`. With one lane it is a straight line between the
 * facing borders, its label in the middle; with more, a quadratic curve whose middle sits its lane's
 * offset off that line (control point twice as far), lanes centred on the line, each label on its
 * curve, stepped along the line as `labelStep` says. When that runs through one of `obstacles` (the
 * other states), it bends further out, the nearest way round that clears them.
 */
export function routeEdge(from: Rect, to: Rect, lane: Lane, label: { width: number; height: number }, obstacles: Rect[] = []): Route {
  const a = center(from);
  const b = center(to);
  // the pair's own frame, so both directions agree which side is which
  const [p, q] = lane.forward ? [a, b] : [b, a];
  const len = Math.hypot(q.x - p.x, q.y - p.y) || 1;
  const dir = { x: (q.x - p.x) / len, y: (q.y - p.y) / len };
  const normal = { x: -dir.y, y: dir.x };
  const k = centredIndex(lane);
  const mid = { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
  const shape = (offset: number) => {
    if (offset === 0) return { source: borderPoint(from, b), control: null, target: borderPoint(to, a, 2) }; // 2 px short: the arrow head touches the border
    const control = { x: mid.x + normal.x * offset * 2, y: mid.y + normal.y * offset * 2 };
    return { source: borderPoint(from, control), control, target: borderPoint(to, control, 2) };
  };
  const offset = k * LANE_GAP;
  let route = shape(offset);
  const box = routeReach(from, to, lane);
  const near = obstacles.filter((r) => overlaps(r, box));
  if (near.length > 0 && crosses(route.source, route.control, route.target, near)) {
    for (const extra of DETOURS) {
      // lanes of a pair detour together, on their own side when they have one
      const candidate = shape(offset + (k < 0 ? -extra : extra));
      if (!crosses(candidate.source, candidate.control, candidate.target, near)) {
        route = candidate;
        break;
      }
    }
  }
  const { source, control, target } = route;
  if (!control)
    return {
      path: `M ${source.x},${source.y} L ${target.x},${target.y}`,
      labelX: (source.x + target.x) / 2,
      labelY: (source.y + target.y) / 2,
      source,
      target,
      control,
    };
  // the label where the curve is k steps along the line from the middle of the gap between the two
  // states (the curve's along-line coordinate is linear in t: its control point sits over the middle)
  const along = (pt: Point) => dot({ x: pt.x - mid.x, y: pt.y - mid.y }, dir);
  const [s0, s1] = [along(source), along(target)];
  const want = k * labelStep(dir, normal, label);
  const t = Math.min(0.85, Math.max(0.15, s1 === s0 ? 0.5 : 0.5 + want / (s1 - s0)));
  const at = bezier(source, control, target, t);
  return { path: `M ${source.x},${source.y} Q ${control.x},${control.y} ${target.x},${target.y}`, labelX: at.x, labelY: at.y, source, target, control };
}

/** The point of `route` a fraction `t` of the way along its curve (0 at its source, 1 at its target). */
export function routePoint(route: Route, t: number): Point {
  const { source, control, target } = route;
  if (control) return bezier(source, control, target, t);
  return { x: source.x + (target.x - source.x) * t, y: source.y + (target.y - source.y) * t };
}

/** True when `route` runs through one of `obstacles` (as `routeEdge` tests its tries). */
export const routeCrosses = (route: Route, obstacles: Rect[]) => crosses(route.source, route.control, route.target, obstacles);
