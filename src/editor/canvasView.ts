// The state canvas's view for the controls outside it (block picker, shortcuts, the canvas toolbar):
// the mounted canvas registers what it shows; new states are placed in view and shown, the
// automatic layout is applied and fitted; the add's own computation is warmed up once.
import { autoLayout, estimateStateSize, type Point, type Size } from '../program/layout';
import type { ProgramState, StateKind } from '../program/types';
import { addState, isRefusal } from '../program/stateEdits';
import { validateProgram } from '../program/validate';
import { addStateAt, addStateWithBehavior, placeStatesAt } from '../store/programActions';
import { useProgramStore } from '../store/programStore';
import { useRobotStore } from '../store/robotStore';
import { useSelectionStore } from '../store/selectionStore';
import type { InternalNode, ReactFlowState } from '@xyflow/react';
import type { ObjectiveKindName } from '../solver/types';
import type { StateRect } from './edgeGeometry';
import { overlaps, type Rect } from './edgeRoute';
import { contains, freeSpot, preferredCenter } from './placement';

export type CanvasView = {
  /** The part of the canvas on screen, in canvas coordinates. */
  visible: () => Rect;
  /** The measured size of each state on screen. */
  sizes: () => ReadonlyMap<string, Size>;
  /** Pans (zoom kept) so `rect` is in the middle of the view: a slide of 200 ms, or at once (`slide` false). */
  center: (rect: Rect, slide: boolean) => void;
  fit: () => void;
};

/** The part of the canvas on screen, in canvas coordinates, from React Flow's store. */
export function viewRect(s: ReactFlowState): Rect {
  const [tx, ty, zoom] = s.transform;
  return { x: -tx / zoom, y: -ty / zoom, width: s.width / zoom, height: s.height / zoom };
}

/** A state's rectangle on the canvas as React Flow's store holds it (no size until it is measured). */
export function nodeRect(n: InternalNode): StateRect {
  const { x, y } = n.internals.positionAbsolute;
  return { id: n.id, x, y, width: n.measured.width ?? 0, height: n.measured.height ?? 0 };
}

let view: CanvasView | null = null;

/** The canvas registers itself while mounted (returns the unregister). */
export function registerCanvasView(v: CanvasView): () => void {
  view = v;
  return () => void (view === v && (view = null));
}

const rectOf = (s: ProgramState, sizes: ReadonlyMap<string, Size>): Rect => {
  const { width, height } = sizes.get(s.id) ?? estimateStateSize(s);
  return { x: s.position.x, y: s.position.y, width, height };
};

/** A free spot for a new state: near `near` (its centre), else right of the selected state, else the middle of the view. */
function spotFor(kind: StateKind, near?: Point): { at: Point; size: Size } {
  const { states } = useProgramStore.getState().program;
  const sizes = view?.sizes() ?? new Map<string, Size>();
  const size = estimateStateSize({ id: '', name: '', kind, position: { x: 0, y: 0 }, items: [] });
  const sel = useSelectionStore.getState().selection;
  const selected = sel && sel.kind !== 'transition' ? states.find((s) => s.id === sel.stateId) : undefined;
  const visible = view?.visible() ?? { x: 0, y: 0, width: 800, height: 600 };
  const center = near ?? preferredCenter(visible, selected ? rectOf(selected, sizes) : null, size);
  return {
    at: freeSpot(
      states.map((s) => rectOf(s, sizes)),
      size,
      center,
    ),
    size,
  };
}

/**
 * Brings a new state into view when it is not wholly on screen: one partly in view slides in, one
 * out of view is jumped to. A slide across a crowded canvas redraws the states it passes on each of
 * its frames (text given and taken by rowText.ts): in a 200-state program at 100 % that was ~75 ms
 * of main-thread work more than the jump (issue 14), for a view the designer cannot read as it flies.
 */
function reveal(at: Point, size: Size): void {
  if (!view) return;
  const [visible, rect] = [view.visible(), { ...at, ...size }];
  if (!contains(visible, rect)) view.center(rect, overlaps(visible, rect));
}

/** Adds a state (or Power On / Off) where the designer is looking, free of other states, and shows it. */
export function addStateInView(kind: StateKind, near?: Point): string | null {
  const { at, size } = spotFor(kind, near);
  const id = addStateAt(kind, at);
  if (id) reveal(at, size);
  return id;
}

/** A behaviour dropped on empty canvas: a new state holding it, at the free spot nearest the drop. */
export function addBehaviorStateInView(kind: ObjectiveKindName, near: Point): void {
  const { at, size } = spotFor('state', near);
  addStateWithBehavior(kind, at);
  reveal(at, size);
}

let warmedUp = false;

/**
 * Once a page, while it is idle after a program opened: what an add computes before it changes
 * anything (the free spot, the program with one more state, that program's validation), with the
 * answers thrown away. The page's first add ran that code cold: its click handler took 10 ms where
 * a later add's takes 3 (issue 14). The solver's worker warms up the same way.
 */
export function warmUpAdd(): void {
  if (warmedUp || !view) return;
  warmedUp = true;
  const { at } = spotFor('state');
  const added = addState(useProgramStore.getState().program, 'state', at);
  if (isRefusal(added)) return;
  const { info, name } = useRobotStore.getState();
  validateProgram(added.program, info, name);
}

/** The automatic layout (dagre), as one undoable edit, then the view fitted to it. */
export function arrangeStates(): void {
  const visible = view?.visible() ?? { x: 0, y: 0, width: 800, height: 600 };
  const { positions } = autoLayout(useProgramStore.getState().program, Object.fromEntries(view?.sizes() ?? []), visible);
  if (placeStatesAt(positions)) setTimeout(() => view?.fit(), 0);
}
