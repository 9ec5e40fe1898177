// Automatic layout of a program's states with dagre (layered graph drawing): states in ranks along
// the transitions, both directions tried, the one that fits the visible canvas at the larger zoom
// kept. Pure: sizes and the viewport come from the caller (the canvas measures its nodes).
import dagre from '@dagrejs/dagre';
import type { Program, ProgramState, Transition } from './types';

export type Size = { width: number; height: number };
export type Point = { x: number; y: number };
export type Direction = 'LR' | 'TB';

/** How a transition's label is drawn (font 11 px, padding 7 px each side, border). */
export const LABEL_HEIGHT = 22;
export function estimateLabelWidth(text: string): number {
  return Math.ceil(text.length * 6.2 + 18);
}

/** A transition's trigger as its canvas label says it. */
export function triggerLabel(t: Transition): string {
  return t.trigger.type === 'event' ? `on “${t.trigger.label}”` : `after ${t.trigger.seconds} s`;
}

/** The whole text of a transition's label on the canvas: its trigger and blend. */
export const transitionLabel = (t: Transition): string => `${triggerLabel(t)} · ${t.blend} s`;

/** A state's size before the canvas has measured it: its width (editor.css), header plus one row per item. */
export function estimateStateSize(state: ProgramState): Size {
  if (state.kind !== 'state') return { width: 130, height: 40 };
  const rows = state.collapsed ? 1 : state.items.length + 1;
  return { width: 250, height: 42 + rows * 26 };
}

const sizeOf = (state: ProgramState, sizes: Record<string, Size>): Size => sizes[state.id] ?? estimateStateSize(state);

/** Top-left positions (what a state stores) of one dagre layout, the bounding box at (0, 0). */
export function layeredPositions(program: Program, sizes: Record<string, Size>, direction: Direction): Record<string, Point> {
  const g = new dagre.graphlib.Graph({ multigraph: true });
  // room between ranks for the labels of the edges crossing them
  const widest = Math.max(0, ...program.transitions.map((t) => estimateLabelWidth(transitionLabel(t))));
  g.setGraph({
    rankdir: direction,
    nodesep: direction === 'LR' ? 50 : 60,
    ranksep: direction === 'LR' ? Math.max(90, widest * 0.6) : 90,
    marginx: 0,
    marginy: 0,
  });
  g.setDefaultEdgeLabel(() => ({}));
  for (const s of program.states) g.setNode(s.id, { ...sizeOf(s, sizes) });
  const powerOn = program.states.find((s) => s.kind === 'powerOn');
  for (const t of program.transitions) {
    if (!g.hasNode(t.from) || !g.hasNode(t.to)) continue;
    // edges out of Power On pull hardest, so the program reads from where it starts
    g.setEdge(t.from, t.to, { weight: t.from === powerOn?.id ? 3 : 1, minlen: 1 }, t.id);
  }
  dagre.layout(g);
  const raw: Record<string, Point> = {};
  for (const s of program.states) {
    const n = g.node(s.id);
    const { width, height } = sizeOf(s, sizes);
    raw[s.id] = { x: n.x - width / 2, y: n.y - height / 2 };
  }
  const minX = Math.min(...Object.values(raw).map((p) => p.x));
  const minY = Math.min(...Object.values(raw).map((p) => p.y));
  return Object.fromEntries(Object.entries(raw).map(([id, p]) => [id, { x: Math.round(p.x - minX), y: Math.round(p.y - minY) }]));
}

/** The bounding box of states placed at `positions`. */
export function extent(program: Program, sizes: Record<string, Size>, positions: Record<string, Point>): Size {
  let width = 0;
  let height = 0;
  for (const s of program.states) {
    const p = positions[s.id] ?? s.position;
    const size = sizeOf(s, sizes);
    width = Math.max(width, p.x + size.width);
    height = Math.max(height, p.y + size.height);
  }
  return { width, height };
}

/** The zoom at which a box of `content` fits in `viewport`. */
export const fitZoom = (content: Size, viewport: Size) => Math.min(viewport.width / Math.max(1, content.width), viewport.height / Math.max(1, content.height));

/** The layout (left-to-right or top-to-bottom) that fits `viewport` at the larger zoom; top-to-bottom only when clearly (5 %) larger. */
export function autoLayout(program: Program, sizes: Record<string, Size>, viewport: Size): { direction: Direction; positions: Record<string, Point> } {
  const lr = layeredPositions(program, sizes, 'LR');
  const tb = layeredPositions(program, sizes, 'TB');
  const zoomLr = fitZoom(extent(program, sizes, lr), viewport);
  const zoomTb = fitZoom(extent(program, sizes, tb), viewport);
  return zoomTb > zoomLr * 1.05 ? { direction: 'TB', positions: tb } : { direction: 'LR', positions: lr };
}

/** Moves every state to its position in `positions` (one edit). */
export function placeStates(program: Program, positions: Record<string, Point>): Program {
  return { ...program, states: program.states.map((s) => (positions[s.id] ? { ...s, position: positions[s.id] } : s)) };
}
