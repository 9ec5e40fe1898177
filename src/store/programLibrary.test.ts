import { describe, expect, it } from 'vitest';
import { newProgram } from '../program/newProgram';
import { addState, renameState } from '../program/stateEdits';
import { AUTOSAVE_KEY, autosaveText, BROKEN_AUTOSAVE_KEY, deleteFromLibrary, listLibrary, readAutosave, saveToLibrary, writeAutosave } from './programLibrary';
import { MemoryStorage } from '../../tests/helpers/memoryStorage';

describe('program library', () => {
  it('round-trips the autosave', () => {
    const storage = new MemoryStorage();
    expect(readAutosave(storage)).toEqual({ save: null, issues: [] });
    const program = newProgram({ preset: 'panda' }, 'Mine');
    writeAutosave(storage, { program, docName: 'Mine' });
    expect(readAutosave(storage)).toEqual({ save: { program, docName: 'Mine' }, issues: [] });
  });

  it('moves an unreadable autosave aside and reports why', () => {
    const storage = new MemoryStorage();
    storage.setItem(AUTOSAVE_KEY, JSON.stringify({ program: { format: 'brio.program', version: 1 } }));
    const r = readAutosave(storage);
    expect(r.save).toBeNull();
    expect(r.issues.length).toBeGreaterThan(0);
    expect(storage.getItem(BROKEN_AUTOSAVE_KEY)).toContain('brio.program');
  });

  it('saves, lists newest first, reports broken entries, and deletes', () => {
    const storage = new MemoryStorage();
    saveToLibrary(storage, 'A', newProgram(undefined, 'A'), new Date('2024-01-01'));
    saveToLibrary(storage, 'B', newProgram(undefined, 'B'), new Date('2024-02-01'));
    const raw = JSON.parse(storage.getItem('brio.library')!);
    raw.C = { savedAt: 'x', program: { nope: true } };
    storage.setItem('brio.library', JSON.stringify(raw));
    const list = listLibrary(storage);
    expect(list.entries.map((e) => e.name)).toEqual(['B', 'A']);
    expect(list.unreadable.map((u) => u.name)).toEqual(['C']);
    deleteFromLibrary(storage, 'B');
    expect(listLibrary(storage).entries.map((e) => e.name)).toEqual(['A']);
  });

  it('writes the autosave as JSON.stringify would, reusing the text of unchanged states', () => {
    const start = newProgram({ preset: 'panda' }, 'Mine');
    const added = addState(start, 'state', { x: 200, y: 0 }, 'Idle');
    if ('refused' in added) throw new Error(added.refused);
    const save = { program: added.program, docName: 'states' };
    expect(autosaveText(save)).toBe(JSON.stringify(save));
    const renamed = renameState(added.program, added.program.states.at(-1)!.id, '"states":[] \u0000brio:states\u0000');
    if ('refused' in renamed) throw new Error(renamed.refused);
    const again = { program: renamed, docName: null };
    expect(autosaveText(again)).toBe(JSON.stringify(again));
    expect(JSON.parse(autosaveText(again))).toEqual(again);
  });
});
