import { beforeEach, describe, expect, it } from 'vitest';
import { findItem } from '../program/itemEdits';
import { twoStateProgram } from '../program/testPrograms';
import { newProgram } from '../program/newProgram';
import type { Program } from '../program/types';
import type { PlaybackCommand } from '../worker/protocol';
import { usePlaybackStore } from './playbackStore';
import { openProgram, renameProgram, setRootBounds, setSeed, undo } from './documentActions';
import {
  addObstacle,
  beginGesture,
  commitGesture,
  deleteTransition,
  editTransition,
  moveObstacle,
  moveStatesTo,
  removeObstacle,
  resizeObstacle,
  setGoal,
} from './programActions';
import { useProgramStore } from './programStore';
import { useUiStore } from './uiStore';

const store = () => useProgramStore.getState();
const program = () => store().program;
const goalOf = (id: string) => {
  const found = findItem(program(), id);
  return found?.item.type === 'property' ? found.item.goal : undefined;
};

beforeEach(() => {
  useProgramStore.setState({ program: twoStateProgram(), past: [], future: [], docName: null, lastEdit: null, gesture: null });
  useUiStore.setState({ notice: null });
});

describe('program actions', () => {
  it('make a gizmo drag of a goal one undo step, the goal following at once', () => {
    const start = program();
    beginGesture();
    for (const value of [-1.9, -1.5, -1.2]) {
      setGoal('rest-elbow', { type: 'Scalar', value });
      expect(goalOf('rest-elbow')).toEqual({ type: 'Scalar', value });
    }
    commitGesture();
    expect(store().past).toEqual([start]);
    undo();
    expect(goalOf('rest-elbow')).toEqual({ type: 'Scalar', value: -2 });
  });

  it('move several dragged states in one step, leaving out a position a state refuses', () => {
    moveStatesTo({ reach: { x: 250.4, y: 10 }, rest: { x: Number.NaN, y: 0 }, off: { x: 700, y: 20 } });
    const at = (id: string) => program().states.find((s) => s.id === id)!.position;
    expect([at('reach'), at('rest'), at('off')]).toEqual([
      { x: 250, y: 10 },
      { x: 400, y: 0 },
      { x: 700, y: 20 },
    ]);
    expect(store().past).toHaveLength(1);
  });

  it('add, drag, resize and remove an obstacle, a drag merging into one step', () => {
    const name = addObstacle('Box')!;
    expect(program().environment.map((s) => s.name)).toEqual([name]);
    moveObstacle(name, { translation: [0.5, 0, 0.2], rotation: [0, 0, 0, 1] });
    moveObstacle(name, { translation: [0.6, 0, 0.2], rotation: [0, 0, 0, 1] });
    resizeObstacle(name, [2, 1, 1]);
    expect(program().environment[0]).toMatchObject({ pose: { translation: [0.6, 0, 0.2] }, size: [0.3, 0.15, 0.15] });
    expect(store().past).toHaveLength(2); // added; then moved and resized under one key
    expect(removeObstacle(name)).toBe(true);
    expect(removeObstacle(name)).toBe(false);
    expect(useUiStore.getState().notice?.text).toMatch(/no object named/);
  });

  it('edit a transition (quick edits of one field merge) and delete it', () => {
    editTransition('t1', { blend: 0.6 }, 'blend');
    editTransition('t1', { blend: 0.7 }, 'blend');
    expect(program().transitions.find((t) => t.id === 't1')!.blend).toBe(0.7);
    expect(store().past).toHaveLength(1);
    deleteTransition('t1');
    expect(program().transitions.map((t) => t.id)).toEqual(['t2', 't3', 't4']);
  });
});

describe('document actions', () => {
  it('set the seed as a whole number, the root bounds and the name, each undoable', () => {
    setSeed(7.6);
    expect(program().settings.seed).toBe(8);
    const bounds = program().rootBounds.map((b, i) => (i === 2 ? { value: 0.1, delta: 0.05 } : b)) as Program['rootBounds'];
    setRootBounds(bounds);
    expect(program().rootBounds[2]).toEqual({ value: 0.1, delta: 0.05 });
    renameProgram('K');
    renameProgram('Kiosk');
    expect(program().name).toBe('Kiosk');
    expect(store().past).toHaveLength(3);
  });

  it('stop a run before opening another program in its place, and leave a stopped session alone', () => {
    const sent: PlaybackCommand[] = [];
    usePlaybackStore.setState({ controller: (c) => sent.push(c) });
    for (const mode of ['playing', 'paused', 'ended', 'preview'] as const) {
      usePlaybackStore.setState({ mode });
      openProgram(newProgram(), null);
    }
    expect(sent).toEqual([{ type: 'stop' }, { type: 'stop' }, { type: 'stop' }]);
    expect(program().name).toBe('Untitled program');
    usePlaybackStore.setState({ controller: null, mode: 'loading' });
  });
});
