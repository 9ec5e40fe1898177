import { describe, expect, it } from 'vitest';
import { LABEL_HEIGHT } from '../program/layout';
import { overlaps, routeEdge, routePoint, type Rect } from './edgeRoute';
import { spreadLabels, type LabelInput, type LabelPlace } from './labelSpread';

const one = { index: 0, count: 1, forward: true, widestLabel: '' };
const label = { width: 120, height: LABEL_HEIGHT };
const input = (from: Rect, to: Rect, width = label.width): LabelInput => ({
  route: routeEdge(from, to, one, { width, height: LABEL_HEIGHT }),
  width,
  ends: [from, to],
});
const box = (p: LabelPlace, width = label.width): Rect => ({ x: p.x - width / 2, y: p.y - LABEL_HEIGHT / 2, width, height: LABEL_HEIGHT });
const state = (x: number, y: number): Rect => ({ x, y, width: 220, height: 60 });

describe('spreadLabels', () => {
  // Power On → Reach and Reach → Rest as the editor test builds them: two arrows whose middles are 110 px apart
  const on = state(0, 400);
  const reach = state(120, 0);
  const rest = state(160, 420);

  it('leaves a label whose middle is clear where its route puts it', () => {
    const far = input(state(0, 0), state(600, 0));
    const [at] = spreadLabels([far]);
    expect(at).toEqual({ x: far.route!.labelX, y: far.route!.labelY });
  });

  it('puts the label of a short straight arrow beside it (above, or right of an upright one), not over it', () => {
    const inside = (r: Rect, p: { x: number; y: number }) => p.x > r.x && p.x < r.x + r.width && p.y > r.y && p.y < r.y + r.height;
    const hidden = (l: LabelInput, at: LabelPlace) =>
      Array.from({ length: 21 }, (_, i) => routePoint(l.route!, i / 20)).filter((p) => inside(box(at, l.width), p)).length;
    const across = input(state(0, 0), state(300, 0), 84); // the 80 px between the states' sides
    const upright = input(state(0, 0), { x: 0, y: 90, width: 220, height: 60 }, 84);
    expect(across.route!.control).toBeNull();
    expect(hidden(across, { x: across.route!.labelX, y: across.route!.labelY })).toBeGreaterThan(15); // on the arrow it hides it
    const [a, u] = spreadLabels([across, upright]);
    expect(hidden(across, a!)).toBe(0);
    expect(hidden(upright, u!)).toBe(0);
    expect(a!.y).toBeLessThan(across.route!.labelY);
    expect(a!.x).toBeCloseTo(across.route!.labelX);
    expect(u!.x).toBeGreaterThan(upright.route!.labelX);
  });

  it('keeps the label of a short arrow on it where beside it the label would be in its states (one above the other, as in Cobot)', () => {
    const [top, below] = [state(0, 0), state(140, 110)]; // 50 px apart, askew; the label about as wide as they are
    const stacked = input(top, below, 200);
    const [at] = spreadLabels([stacked]);
    expect(at).toEqual({ x: stacked.route!.labelX, y: stacked.route!.labelY });
    expect([top, below].some((r) => overlaps(r, box(at!, 200)))).toBe(false);
  });

  it('slides a later label along its own arrow off an earlier one, clear of its states', () => {
    const first = input(on, reach, 120);
    const second = input(reach, rest, 160);
    // as routed, the two labels overlap
    expect(overlaps(box({ x: first.route!.labelX, y: first.route!.labelY }, 120), box({ x: second.route!.labelX, y: second.route!.labelY }, 160))).toBe(true);
    const [a, b] = spreadLabels([first, second]);
    expect(a).toEqual({ x: first.route!.labelX, y: first.route!.labelY });
    expect(overlaps(box(a!, 120), box(b!, 160), 4)).toBe(false);
    // on its arrow: at one of the fractions it tries
    const along = [0.38, 0.62, 0.3, 0.7, 0.22, 0.78].map((t) => routePoint(second.route!, t));
    expect(along).toContainEqual(b);
    expect([reach, rest].some((r) => overlaps(r, box(b!, 160)))).toBe(false);
  });

  it('keeps a label at its middle when no place along its arrow is clear, and none for a transition without a route', () => {
    // three transitions across one 80 px gap: the later two find no clear place along it
    const short = input(state(0, 0), state(0, 140));
    const places = spreadLabels([short, short, short, { route: null, width: 100, ends: [] }]);
    expect(places[3]).toBeNull();
    expect(places[2]).toEqual({ x: short.route!.labelX, y: short.route!.labelY });
  });

  it('keeps the margin between labels on either side of a grid cell border', () => {
    const flat = (x: number, from: number, to: number): LabelInput => ({
      route: { path: '', labelX: x, labelY: 50, source: { x: from, y: 50 }, target: { x: to, y: 50 }, control: null },
      width: 100,
      ends: [],
    });
    // the first label ends at x = 158, the second's middle would start it at 161: 3 px apart, under
    // the 4 px kept, across the grid line at x = 160; along its arrow (111 → 311) it finds room
    const [a, b] = spreadLabels([flat(108, 0, 216), flat(211, 111, 311)]);
    expect(a).toEqual({ x: 108, y: 50 });
    expect(b).toEqual({ x: 111 + 0.62 * 200, y: 50 });
  });

  it('parts the labels of two arrows crossing at their middles', () => {
    const down = input(state(0, 0), state(600, 500));
    const up = input(state(600, 0), state(0, 500));
    expect(overlaps(box({ x: down.route!.labelX, y: down.route!.labelY }), box({ x: up.route!.labelX, y: up.route!.labelY }))).toBe(true);
    const [a, b] = spreadLabels([down, up]);
    expect(overlaps(box(a!), box(b!), 4)).toBe(false);
  });
});
