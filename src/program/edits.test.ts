import { describe, expect, it } from 'vitest';
import { addGroup, addProperty, findItem, moveItem, nudgeItem, removeItem, updateItem } from './itemEdits';
import { addState, deleteStates, duplicateStates, isRefusal, pasteStates, renameState } from './stateEdits';
import { twoStateProgram } from './testPrograms';
import { addTransition, removeTransition, updateTransition } from './transitionEdits';
import type { Program } from './types';
import { validateProgram } from './validate';

function ok<T>(r: T | { refused: string }): T {
  if (isRefusal(r)) throw new Error(r.refused);
  return r as T;
}

describe('state edits', () => {
  it('adds states with unique names; only one Power On and one Power Off', () => {
    const p = twoStateProgram();
    const a = ok(addState(p, 'state', { x: 1, y: 2 }));
    const b = ok(addState(a.program, 'state', { x: 1, y: 2 }));
    expect(b.program.states.slice(-2).map((s) => s.name)).toEqual(['State', 'State 2']);
    expect(addState(p, 'powerOff', { x: 0, y: 0 })).toEqual({ refused: expect.stringContaining('already has a Power Off') });
  });

  it('renames (not to blank), deletes with transitions, and keeps Power On', () => {
    const p = twoStateProgram();
    expect(isRefusal(renameState(p, 'reach', '  '))).toBe(true);
    const gone = ok(deleteStates(p, ['rest'])) as Program;
    expect(gone.states.map((s) => s.id)).toEqual(['on', 'reach', 'off']);
    expect(gone.transitions.map((t) => t.id)).toEqual(['t1', 't4']);
    expect(isRefusal(deleteStates(p, ['on']))).toBe(true);
  });

  it('duplicates and pastes with fresh ids, copying inner transitions; the result stays valid', () => {
    const p = twoStateProgram();
    const d = duplicateStates(p, ['reach', 'rest']);
    expect(d.ids).toHaveLength(2);
    const copies = d.program.states.filter((s) => d.ids.includes(s.id));
    expect(copies.map((s) => s.name)).toEqual(['Reach copy', 'Rest copy']);
    expect(copies[0].items[0].id).not.toBe('reach-hand');
    expect(d.program.transitions.filter((t) => d.ids.includes(t.from))).toHaveLength(2);
    expect(validateProgram(d.program, null).filter((i) => i.severity === 'error')).toEqual([]);
    const pasted = pasteStates(p, [p.states[0]], []);
    expect(pasted.program.states.at(-1)!.kind).toBe('state');
  });
});

describe('item edits', () => {
  it('adds a property with robot names and a default goal, into a group or the top level', () => {
    const p = twoStateProgram();
    const r = ok(addProperty(p, 'PositionLiveliness', { stateId: 'rest', groupId: null, index: 0 }, { links: ['base', 'hand'], joints: [] }));
    const added = r.program.states[2].items[0];
    expect(added).toMatchObject({ behavior: { kind: 'PositionLiveliness', link: 'hand', frequency: 0.5 }, goal: { type: 'Size' } });
    const g = ok(addProperty(p, 'JointMatch', { stateId: 'reach', groupId: 'reach-group' }, { links: [], joints: ['j'] }));
    expect(findItem(g.program, g.id)?.group?.id).toBe('reach-group');
    expect(isRefusal(addProperty(p, 'JointMatch', { stateId: 'on', groupId: null }))).toBe(true);
  });

  it('moves items by index, into and out of groups, and refuses nesting groups', () => {
    const p = twoStateProgram();
    const moved = ok(moveItem(p, 'reach-hand', { stateId: 'reach', groupId: 'reach-group', index: 0 })) as Program;
    expect(findItem(moved, 'reach-hand')?.group?.id).toBe('reach-group');
    expect(moved.states[1].items).toHaveLength(1);
    const out = ok(moveItem(moved, 'reach-level', { stateId: 'rest', groupId: null, index: 0 })) as Program;
    expect(out.states[2].items.map((i) => i.id)).toEqual(['reach-level', 'rest-elbow']);
    const group = ok(addGroup(p, { stateId: 'reach', groupId: null }));
    expect(moveItem(group.program, group.id, { stateId: 'reach', groupId: 'reach-group' })).toEqual({ refused: expect.stringContaining('do not nest') });
    expect(findItem(group.program, group.id)?.group).toBeNull();
  });

  it('nudges with the keyboard, clamped at the ends', () => {
    const p = twoStateProgram();
    const down = ok(nudgeItem(p, 'reach-hand', 1)) as Program;
    expect(down.states[1].items.map((i) => i.id)).toEqual(['reach-group', 'reach-hand']);
    expect(nudgeItem(down, 'reach-hand', 1)).toBe(down);
  });

  it('updates name, mute, override and goal, but never the kind; removes items', () => {
    const p = twoStateProgram();
    const u = ok(updateItem(p, 'reach-level', { muted: true, weightOverride: 4 })) as Program;
    expect(findItem(u, 'reach-level')?.item).toMatchObject({ muted: true, weightOverride: 4 });
    expect(isRefusal(updateItem(p, 'reach-hand', { behavior: { kind: 'JointLimits' } }))).toBe(true);
    const g = ok(updateItem(p, 'reach-group', { priority: 'critical' })) as Program;
    expect(findItem(g, 'reach-group')?.item).toMatchObject({ priority: 'critical', items: [expect.objectContaining({ id: 'reach-level' })] });
    expect(findItem(ok(removeItem(p, 'reach-level')) as Program, 'reach-level')).toBeUndefined();
  });
});

describe('transition edits', () => {
  it('adds a transition, refusing loops, duplicates, leaving Power Off and entering Power On', () => {
    const p = twoStateProgram();
    const r = ok(addTransition(p, 'rest', 'off'));
    expect(r.program.transitions.at(-1)).toMatchObject({ from: 'rest', to: 'off', trigger: { type: 'timer', seconds: 1 }, blend: 0.5 });
    expect(addTransition(p, 'reach', 'rest')).toEqual({ refused: expect.stringContaining('already exists') });
    expect(isRefusal(addTransition(p, 'reach', 'reach'))).toBe(true);
    expect(isRefusal(addTransition(p, 'off', 'reach'))).toBe(true);
    expect(isRefusal(addTransition(p, 'reach', 'on'))).toBe(true);
  });

  it('edits a trigger and blend, refusing an identical twin; removes', () => {
    const p = twoStateProgram();
    const u = ok(updateTransition(p, 't2', { trigger: { type: 'timer', seconds: 3 }, blend: 2 })) as Program;
    expect(u.transitions[1]).toMatchObject({ trigger: { type: 'timer', seconds: 3 }, blend: 2 });
    const twin = { ...p, transitions: [...p.transitions, { id: 't9', from: 'reach', to: 'rest', trigger: { type: 'timer' as const, seconds: 5 }, blend: 0 }] };
    expect(isRefusal(updateTransition(twin, 't9', { trigger: { type: 'event', label: 'person approaches' } }))).toBe(true);
    expect((ok(removeTransition(p, 't2')) as Program).transitions).toHaveLength(3);
  });
});
