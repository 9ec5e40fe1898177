import { beforeEach, describe, expect, it } from 'vitest';
import { addProperty } from '../program/itemEdits';
import { newProgram } from '../program/newProgram';
import { addState, renameState } from '../program/stateEdits';
import { COALESCE_MS, HISTORY_LIMIT, selectDocumentName, useProgramStore } from './programStore';
import { useUiStore } from './uiStore';

const store = () => useProgramStore.getState();
const idleId = () => store().program.states.find((s) => s.kind === 'state')!.id;

beforeEach(() => {
  const withIdle = addState(newProgram(), 'state', { x: 200, y: 0 }, 'Idle');
  if ('refused' in withIdle) throw new Error(withIdle.refused);
  useProgramStore.setState({ program: withIdle.program, past: [], future: [], docName: null, lastEdit: null, gesture: null });
  useUiStore.setState({ notice: null });
});

describe('program store: undo / redo', () => {
  it('undoes and redoes every edit in order', () => {
    const start = store().program;
    store().apply(renameState(store().program, idleId(), 'Wave'));
    const renamed = store().program;
    const added = addState(store().program, 'state', { x: 10, y: 10 });
    if ('refused' in added) throw new Error(added.refused);
    store().apply(added.program);
    expect(store().program.states).toHaveLength(4);
    store().undo();
    expect(store().program).toBe(renamed);
    store().undo();
    expect(store().program).toBe(start);
    store().undo(); // nothing more to undo
    expect(store().program).toBe(start);
    store().redo();
    store().redo();
    expect(store().program.states).toHaveLength(4);
    expect(store().future).toEqual([]);
  });

  it('drops the redo future on a new edit', () => {
    store().apply(renameState(store().program, idleId(), 'A'));
    store().undo();
    store().apply(renameState(store().program, idleId(), 'B'));
    store().redo();
    expect(store().program.states.find((s) => s.kind === 'state')!.name).toBe('B');
  });

  it('merges quick edits with the same key into one step, and keeps a bounded history', () => {
    const start = store().program;
    store().setName('K');
    store().setName('Ki');
    store().setName('Kiosk');
    expect(store().past).toHaveLength(1);
    store().undo();
    expect(store().program).toBe(start);
    useProgramStore.setState({ lastEdit: { key: 'program-name', at: Date.now() - COALESCE_MS - 1 } });
    for (let i = 0; i < HISTORY_LIMIT + 5; i++) store().apply(renameState(store().program, idleId(), `n${i}`));
    expect(store().past).toHaveLength(HISTORY_LIMIT);
  });

  it('refuses an edit without changing anything, and says why', () => {
    const before = store().program;
    expect(store().apply(addState(store().program, 'powerOn', { x: 0, y: 0 }) as never)).toBe(false);
    expect(store().program).toBe(before);
    expect(store().past).toHaveLength(0);
    expect(useUiStore.getState().notice?.text).toMatch(/already has a Power On/);
  });

  it('follows the robot the user picks (undoable) and replaces the program on open', () => {
    store().setRobot({ preset: 'pepper' });
    expect(store().program.robot).toEqual({ preset: 'pepper' });
    const r = addProperty(store().program, 'JointMatch', { stateId: idleId(), groupId: null }, { links: [], joints: ['HeadYaw'] });
    if ('refused' in r) throw new Error(r.refused);
    store().apply(r.program);
    const other = newProgram({ preset: 'panda' }, 'Other');
    store().replace(other, 'Other');
    expect(store().docName).toBe('Other');
    store().undo();
    expect(store().program.robot).toEqual({ preset: 'pepper' });
    store().undo();
    store().undo();
    expect(store().program.robot).toEqual({ preset: 'panda' });
  });
});

describe('program store: gestures (a drag is one undo step)', () => {
  const rename = (name: string) => store().apply(renameState(store().program, idleId(), name), 'gizmo:idle');
  const idleName = () => store().program.states.find((s) => s.kind === 'state')!.name;

  it('applies every edit of a gesture at once and undoes them as one step', () => {
    const start = store().program;
    store().apply(renameState(store().program, idleId(), 'Before'));
    const before = store().program;
    store().beginGesture();
    for (const name of ['d1', 'd2', 'd3']) {
      rename(name);
      expect(idleName()).toBe(name); // live, for the solver
    }
    expect(store().past).toEqual([start]); // nothing recorded until the commit
    store().commitGesture();
    expect(store().past).toEqual([start, before]);
    store().undo();
    expect(store().program).toBe(before);
    store().redo();
    expect(idleName()).toBe('d3');
  });

  it('records nothing for a gesture that changed nothing, and nothing for a refused edit in one', () => {
    store().beginGesture();
    expect(store().apply(renameState(store().program, idleId(), '  '))).toBe(false);
    store().commitGesture();
    expect(store().past).toHaveLength(0);
    expect(store().gesture).toBeNull();
  });

  it('keeps two gestures apart, even with the same key in quick succession', () => {
    for (const name of ['a', 'b']) {
      store().beginGesture();
      rename(name);
      store().commitGesture();
    }
    expect(store().past).toHaveLength(2);
    store().undo();
    expect(idleName()).toBe('a');
  });

  it('closes an open gesture before undo, redo, a replacement or a new gesture', () => {
    const start = store().program;
    store().beginGesture();
    rename('dragged');
    store().undo(); // the drag is committed, then undone
    expect(store().program).toBe(start);
    expect(store().gesture).toBeNull();
    store().beginGesture();
    rename('first');
    store().beginGesture(); // the first one's release never came
    rename('second');
    store().commitGesture();
    expect(store().past).toHaveLength(2);
    store().beginGesture();
    rename('third');
    store().replace(newProgram(), null);
    expect(store().gesture).toBeNull();
    store().undo();
    expect(idleName()).toBe('third');
  });

  it('drops the redo future on the first change of a gesture, and keeps the history bounded', () => {
    rename('x');
    store().undo();
    store().beginGesture();
    rename('y');
    expect(store().future).toEqual([]);
    store().commitGesture();
    useProgramStore.setState({ past: Array.from({ length: HISTORY_LIMIT }, () => store().program) });
    store().beginGesture();
    rename('z');
    store().commitGesture();
    expect(store().past).toHaveLength(HISTORY_LIMIT);
  });
});

describe('program store: restore', () => {
  it('replaces the program and forgets the history (where a session starts)', () => {
    store().apply(renameState(store().program, idleId(), 'Edited'));
    expect(store().past).toHaveLength(1);
    const loads = store().loads;
    const restored = newProgram({ preset: 'ur5' }, 'Restored');
    store().restore(restored, 'Saved name');
    expect(store()).toMatchObject({ program: restored, docName: 'Saved name', past: [], future: [], loads: loads + 1 });
  });
});

describe('document name', () => {
  it('is the name saved under, else the program’s own (export file names use it)', () => {
    const program = newProgram();
    expect(selectDocumentName({ docName: null, program })).toBe(program.name);
    expect(selectDocumentName({ docName: 'Pick and place', program })).toBe('Pick and place');
  });
});
