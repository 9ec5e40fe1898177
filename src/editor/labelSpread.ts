// Transition labels kept off each other. Each label sits where its route puts it (the middle of its
// arrow; lanes of one pair already apart) unless a label placed before it, an earlier transition's,
// is there: then it slides along its own arrow to the nearest place clear of the labels placed and
// of its two states. Two arrows that pass close (Power On → Reach beside Reach → Rest) no longer
// stack their labels. A label as long as its short straight arrow goes beside it, not over it.
// A grid of cells finds the labels near a place, so a 200-transition program costs a few hundred
// box tests, and the answer is run again only when a route changed.
import { LABEL_HEIGHT } from '../program/layout';
import { overlaps, routePoint, type Rect, type Route } from './edgeRoute';

/** What a label is placed from: its route (null while a state is missing), its width, its two states. */
export type LabelInput = { route: Route | null; width: number; ends: readonly Rect[] };
export type LabelPlace = { x: number; y: number };

/** The fractions along an arrow a label tries, nearest its middle first, when the middle is taken. */
const SLIDES = [0.38, 0.62, 0.3, 0.7, 0.22, 0.78];
/** Px kept between two labels. */
const MARGIN = 4;
const CELL = 160;

/** Each label's centre (null where its route is): labels placed in order, none on one placed before it where its arrow allows. */
export function spreadLabels(labels: readonly LabelInput[]): (LabelPlace | null)[] {
  const placed: Rect[] = [];
  const grid = new Map<number, number[]>();
  const out: (LabelPlace | null)[] = [];
  for (const { route, width, ends } of labels) {
    if (!route) {
      out.push(null);
      continue;
    }
    const aside = besideShortArrow(route, width, ends);
    let at: LabelPlace = { x: route.labelX + aside.x, y: route.labelY + aside.y };
    let box = boxAt(at, width);
    if (taken(grid, placed, box)) {
      for (const t of SLIDES) {
        const on = routePoint(route, t);
        const p = { x: on.x + aside.x, y: on.y + aside.y };
        const slid = boxAt(p, width);
        if (!taken(grid, placed, slid) && !ends.some((r) => overlaps(r, slid))) {
          [at, box] = [p, slid];
          break;
        }
      }
    }
    mark(grid, placed.push(box) - 1, box);
    out.push(at);
  }
  return out;
}

/** Px of an arrow left in view beside its label, below which the label moves off the arrow. */
const SHOWN_ARROW = 24;
/** The share of a label beside its arrow that may lie on one of its states (a corner of one). */
const ON_STATE = 0.1;

/** The area of `a` that lies on `b`. */
const sharedArea = (a: Rect, b: Rect) =>
  Math.max(0, Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x)) * Math.max(0, Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y));

/**
 * Where a label goes from its arrow's point so that it does not hide the arrow: nowhere on a long
 * one; beside a short straight one (Rest → Power Off between two close states), just clear of it
 * above (or, on an upright arrow, to its right; else the other side), where on it the label would
 * cover it, head and all. Not beside it where either side lies on one of its states (more than a
 * corner of one: two states askew one above the other, the label as wide as they are): there it
 * stays on the arrow, in view.
 */
function besideShortArrow(route: Route, width: number, ends: readonly Rect[]): LabelPlace {
  const none = { x: 0, y: 0 };
  const [dx, dy] = [route.target.x - route.source.x, route.target.y - route.source.y];
  const length = Math.hypot(dx, dy);
  if (route.control || length === 0) return none;
  const [ux, uy] = [dx / length, dy / length];
  const along = width * Math.abs(ux) + LABEL_HEIGHT * Math.abs(uy); // the label's extent along the arrow
  if (length - along >= SHOWN_ARROW) return none;
  // the normal pointing up, or right on an upright arrow
  let [nx, ny] = [-uy, ux];
  if (ny > 0) [nx, ny] = [-nx, -ny];
  if (Math.abs(ny) < Math.SQRT1_2 && nx < 0) [nx, ny] = [-nx, -ny];
  const across = (width * Math.abs(nx) + LABEL_HEIGHT * Math.abs(ny)) / 2 + MARGIN;
  for (const side of [1, -1]) {
    const offset = { x: side * nx * across, y: side * ny * across };
    const box = boxAt({ x: route.labelX + offset.x, y: route.labelY + offset.y }, width);
    if (!ends.some((r) => sharedArea(r, box) > ON_STATE * box.width * box.height)) return offset;
  }
  return none;
}

const boxAt = (p: LabelPlace, width: number): Rect => ({ x: p.x - width / 2, y: p.y - LABEL_HEIGHT / 2, width, height: LABEL_HEIGHT });

/** A grid cell's key (cells of CELL px; a clash of keys costs only a box test). */
const cellKey = (cx: number, cy: number) => cx * 100_003 + cy;

/** Whether `box` is on (or within MARGIN of) a label placed before: the cells of `box` grown by MARGIN hold every such label. */
function taken(grid: Map<number, number[]>, placed: Rect[], box: Rect): boolean {
  for (let cx = Math.floor((box.x - MARGIN) / CELL); cx <= Math.floor((box.x + box.width + MARGIN) / CELL); cx++)
    for (let cy = Math.floor((box.y - MARGIN) / CELL); cy <= Math.floor((box.y + box.height + MARGIN) / CELL); cy++) {
      const list = grid.get(cellKey(cx, cy));
      if (list) for (const i of list) if (overlaps(placed[i], box, MARGIN)) return true;
    }
  return false;
}

/** Files the placed label `index` under every cell its box reaches. */
function mark(grid: Map<number, number[]>, index: number, box: Rect): void {
  for (let cx = Math.floor(box.x / CELL); cx <= Math.floor((box.x + box.width) / CELL); cx++)
    for (let cy = Math.floor(box.y / CELL); cy <= Math.floor((box.y + box.height) / CELL); cy++) {
      const key = cellKey(cx, cy);
      const list = grid.get(key);
      if (list) list.push(index);
      else grid.set(key, [index]);
    }
}
