import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { newProgram } from '../program/newProgram';
import { MemoryStorage } from '../../tests/helpers/memoryStorage';
import { AUTOSAVE_QUIET_MS, startAutosave, useAutosaveStore } from './autosave';
import { AUTOSAVE_KEY, readAutosave, STATE_PART_PREFIX } from './autosaveStorage';
import { useProgramStore } from './programStore';

const rename = (name: string) => useProgramStore.getState().setName(name);
const savedName = (storage: MemoryStorage) => readAutosave(storage).save?.program.name;
/** How many times the autosave was written (its head key; the states' parts are written as they change). */
const saves = (storage: MemoryStorage) => storage.writesOf.get(AUTOSAVE_KEY) ?? 0;

describe('autosave', () => {
  let storage: MemoryStorage;
  let page: EventTarget;
  let stop: () => void;
  beforeEach(() => {
    vi.useFakeTimers();
    useProgramStore.getState().restore(newProgram({ preset: 'panda' }, 'Start'), null);
    [storage, page] = [new MemoryStorage(), new EventTarget()];
    stop = startAutosave(storage, page);
  });
  afterEach(() => {
    stop();
    vi.useRealTimers();
  });

  it('writes a burst of edits once, when they pause, and says it is pending meanwhile', () => {
    rename('A');
    vi.advanceTimersByTime(AUTOSAVE_QUIET_MS / 2);
    rename('B');
    expect(useAutosaveStore.getState().pending).toBe(true);
    expect(saves(storage)).toBe(0);
    vi.advanceTimersByTime(AUTOSAVE_QUIET_MS);
    expect(saves(storage)).toBe(1);
    expect(savedName(storage)).toBe('B');
    expect(useAutosaveStore.getState().pending).toBe(false);
  });

  it('writes a stream of edits that never pauses at least every 2 s', () => {
    for (let t = 0; t < 2500; t += AUTOSAVE_QUIET_MS / 3) {
      rename(`at ${t}`);
      vi.advanceTimersByTime(AUTOSAVE_QUIET_MS / 3);
    }
    expect(saves(storage)).toBe(1);
  });

  it('writes what is pending at once when the page is closed, and when it stops', () => {
    rename('Before closing');
    page.dispatchEvent(new Event('pagehide'));
    expect(savedName(storage)).toBe('Before closing');
    rename('Before stopping');
    stop();
    expect(savedName(storage)).toBe('Before stopping');
    expect(saves(storage)).toBe(2);
  });

  it('writes every state again after another tab wrote the autosave (its parts are not ours to trust)', () => {
    rename('Mine');
    vi.advanceTimersByTime(AUTOSAVE_QUIET_MS);
    const parts = () => storage.keys().filter((k) => k.startsWith(STATE_PART_PREFIX));
    const writtenOnce = parts().map((k) => storage.writesOf.get(k));
    expect(writtenOnce.length).toBeGreaterThan(0);
    rename('Mine again');
    vi.advanceTimersByTime(AUTOSAVE_QUIET_MS);
    expect(parts().map((k) => storage.writesOf.get(k))).toEqual(writtenOnce); // unchanged states are not rewritten
    page.dispatchEvent(Object.assign(new Event('storage'), { key: AUTOSAVE_KEY }));
    rename('After the other tab');
    vi.advanceTimersByTime(AUTOSAVE_QUIET_MS);
    expect(parts().map((k) => storage.writesOf.get(k))).toEqual(writtenOnce.map((n) => n! + 1));
    expect(savedName(storage)).toBe('After the other tab');
  });

  it('does not write when nothing changed', () => {
    page.dispatchEvent(new Event('pagehide'));
    vi.advanceTimersByTime(5000);
    expect(saves(storage)).toBe(0);
  });
});
