import { beforeEach, describe, expect, it } from 'vitest';
import { twoStateProgram } from '../program/testPrograms';
import { useProgramStore } from '../store/programStore';
import { useSelectionStore } from '../store/selectionStore';
import { addStateInView, registerCanvasView, warmUpAdd, type CanvasView } from './canvasView';
import type { Rect } from './edgeRoute';

/** The view a mounted canvas would register, showing `visible`, recording where it was asked to pan. */
function viewShowing(visible: Rect) {
  const centred: { rect: Rect; slide: boolean }[] = [];
  const view: CanvasView = {
    visible: () => visible,
    sizes: () => new Map(),
    center: (rect, slide) => void centred.push({ rect, slide }),
    fit: () => undefined,
  };
  return { view, centred };
}

let unregister = () => {};
beforeEach(() => {
  unregister();
  useProgramStore.setState({ program: twoStateProgram(), past: [], future: [], docName: null, lastEdit: null, gesture: null });
  useSelectionStore.getState().select(null);
});

describe('addStateInView', () => {
  it('adds a state in the middle of a view with room, and leaves the view alone', () => {
    const { view, centred } = viewShowing({ x: -2000, y: -2000, width: 1600, height: 1200 });
    unregister = registerCanvasView(view);
    const id = addStateInView('state');
    expect(useProgramStore.getState().program.states.some((s) => s.id === id)).toBe(true);
    expect(centred).toEqual([]);
  });

  it('slides to a new state partly in view and jumps to one wholly off screen', () => {
    // a view too small for a state: the free spot is half in it
    const small = viewShowing({ x: -3000, y: -3000, width: 100, height: 100 });
    unregister = registerCanvasView(small.view);
    addStateInView('state');
    expect(small.centred.map((c) => c.slide)).toEqual([true]);
    unregister();
    // asked for a spot near a point far from the view
    const far = viewShowing({ x: 0, y: 0, width: 800, height: 600 });
    unregister = registerCanvasView(far.view);
    addStateInView('state', { x: 10_000, y: 10_000 });
    expect(far.centred.map((c) => c.slide)).toEqual([false]);
  });
});

describe('warmUpAdd', () => {
  it('runs what an add computes and changes nothing: no state, no history, no selection', () => {
    const { view, centred } = viewShowing({ x: -2000, y: -2000, width: 1600, height: 1200 });
    unregister = registerCanvasView(view);
    const before = useProgramStore.getState();
    warmUpAdd();
    const after = useProgramStore.getState();
    expect(after.program).toBe(before.program);
    expect(after.past).toBe(before.past);
    expect(useSelectionStore.getState().selection).toBeNull();
    expect(centred).toEqual([]);
  });
});
