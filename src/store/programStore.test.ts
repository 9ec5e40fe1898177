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
  useProgramStore.setState({ program: withIdle.program, past: [], future: [], docName: null, lastEdit: null });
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

describe('document name', () => {
  it('is the name saved under, else the program’s own (export file names use it)', () => {
    const program = newProgram();
    expect(selectDocumentName({ docName: null, program })).toBe(program.name);
    expect(selectDocumentName({ docName: 'Pick and place', program })).toBe('Pick and place');
  });
});
