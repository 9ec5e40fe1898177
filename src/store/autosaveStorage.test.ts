import { describe, expect, it } from 'vitest';
import { newProgram } from '../program/newProgram';
import { addState, renameState } from '../program/stateEdits';
import type { Program } from '../program/types';
import { MemoryStorage } from '../../tests/helpers/memoryStorage';
import { AUTOSAVE_KEY, BROKEN_AUTOSAVE_KEY, readAutosave, STATE_PART_PREFIX, writeAutosave } from './autosaveStorage';

const parts = (storage: MemoryStorage) => storage.keys().filter((k) => k.startsWith(STATE_PART_PREFIX));

function withStates(n: number): Program {
  let program = newProgram({ preset: 'panda' }, 'Mine');
  for (let i = 0; i < n; i++) {
    const r = addState(program, 'state', { x: 200 * i, y: 0 }, `S${i}`);
    if ('refused' in r) throw new Error(r.refused);
    program = r.program;
  }
  return program;
}

describe('autosave storage', () => {
  it('round-trips the program, one part per state and the rest under the autosave key', () => {
    const storage = new MemoryStorage();
    expect(readAutosave(storage)).toEqual({ save: null, issues: [] });
    const program = withStates(3);
    writeAutosave(storage, { program, docName: 'Mine' });
    expect(parts(storage)).toHaveLength(program.states.length);
    expect(readAutosave(new MemoryStorageCopy(storage))).toEqual({ save: { program, docName: 'Mine' }, issues: [] });
  });

  it('an edit writes the state it changed and the rest, and removes the part it replaced', () => {
    const storage = new MemoryStorage();
    const program = withStates(5);
    writeAutosave(storage, { program, docName: null });
    const before = parts(storage);
    const edited = renameState(program, program.states[3].id, 'Renamed');
    if ('refused' in edited) throw new Error(edited.refused);
    const writes = storage.writes;
    writeAutosave(storage, { program: edited, docName: null });
    expect(storage.writes - writes).toBe(2); // the renamed state's part and the autosave key
    const after = parts(storage);
    expect(after).toHaveLength(before.length);
    expect(before.filter((k) => !after.includes(k))).toHaveLength(1);
    expect(readAutosave(storage).save?.program).toEqual(edited);
  });

  it('reads an autosave of one key (the program whole, before parts) and rewrites it in parts', () => {
    const storage = new MemoryStorage();
    const program = withStates(2);
    storage.setItem(AUTOSAVE_KEY, JSON.stringify({ program, docName: 'Old' }));
    const { save } = readAutosave(storage);
    expect(save).toEqual({ program, docName: 'Old' });
    expect(parts(storage)).toHaveLength(program.states.length);
    const writes = storage.writes;
    writeAutosave(storage, save!);
    expect(storage.writes - writes).toBe(1); // no state changed since: the autosave key only
    expect(readAutosave(storage).save).toEqual({ program, docName: 'Old' });
  });

  it('a missing state part is reported by its place, and the autosave is kept aside whole', () => {
    const storage = new MemoryStorage();
    const program = withStates(3);
    writeAutosave(storage, { program, docName: null });
    const lost = JSON.parse(storage.getItem(AUTOSAVE_KEY)!).program.states[2];
    storage.removeItem(lost);
    const r = readAutosave(storage);
    expect(r.save).toBeNull();
    expect(r.issues).toEqual([{ path: '$.states[2]', message: expect.stringContaining('not in the browser') }]);
    const kept = JSON.parse(storage.getItem(BROKEN_AUTOSAVE_KEY)!);
    expect(kept.program.states.slice(0, 2)).toEqual(program.states.slice(0, 2));
    expect(kept.program.transitions).toEqual(program.transitions);
  });

  it('moves an unreadable autosave aside and reports why', () => {
    const storage = new MemoryStorage();
    storage.setItem(AUTOSAVE_KEY, JSON.stringify({ program: { format: 'brio.program', version: 1 } }));
    const r = readAutosave(storage);
    expect(r.save).toBeNull();
    expect(r.issues.length).toBeGreaterThan(0);
    expect(storage.getItem(BROKEN_AUTOSAVE_KEY)).toContain('brio.program');
  });

  it('reading removes state parts the autosave does not name (another tab’s, a write cut short)', () => {
    const storage = new MemoryStorage();
    const program = withStates(2);
    writeAutosave(storage, { program, docName: null });
    storage.setItem(`${STATE_PART_PREFIX}stray.abc`, '{}');
    storage.setItem('brio.library', '{}');
    expect(readAutosave(storage).save?.program).toEqual(program);
    expect(parts(storage)).toHaveLength(program.states.length);
    expect(storage.getItem('brio.library')).toBe('{}');
  });

  it('a write cut short (storage full) leaves the previous autosave readable', () => {
    const storage = new MemoryStorage();
    const program = withStates(2);
    writeAutosave(storage, { program, docName: 'Before' });
    const full = new FullAfter(storage, 1);
    const grown = addState(program, 'state', { x: 0, y: 400 }, 'One too many');
    if ('refused' in grown) throw new Error(grown.refused);
    const renamed = renameState(grown.program, program.states[1].id, 'Also changed');
    if ('refused' in renamed) throw new Error(renamed.refused);
    expect(() => writeAutosave(full, { program: renamed, docName: 'After' })).toThrow(/quota/);
    expect(readAutosave(new MemoryStorageCopy(storage)).save).toEqual({ program, docName: 'Before' });
  });
});

/** A copy of a storage's contents: what a new page (which has written nothing) would read. */
class MemoryStorageCopy extends MemoryStorage {
  constructor(from: MemoryStorage) {
    super();
    for (const k of from.keys()) this.setItem(k, from.getItem(k)!);
  }
}

/** Storage that refuses writes after `allowed` of them, as a full localStorage does. */
class FullAfter extends MemoryStorage {
  constructor(
    readonly inner: MemoryStorage,
    private allowed: number,
  ) {
    super();
  }
  override get length() {
    return this.inner.length;
  }
  override key(i: number) {
    return this.inner.key(i);
  }
  override getItem(key: string) {
    return this.inner.getItem(key);
  }
  override setItem(key: string, value: string) {
    if (this.allowed-- <= 0) throw new Error('The quota has been exceeded.');
    this.inner.setItem(key, value);
  }
  override removeItem(key: string) {
    this.inner.removeItem(key);
  }
}
