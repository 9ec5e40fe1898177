import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { newProgram } from '../program/newProgram';
import { MemoryStorage } from '../../tests/helpers/memoryStorage';
import { AUTOSAVE_QUIET_MS, startAutosave, useAutosaveStore } from './autosave';
import { readAutosave } from './programLibrary';
import { useProgramStore } from './programStore';

const rename = (name: string) => useProgramStore.getState().setName(name);
const savedName = (storage: MemoryStorage) => readAutosave(storage).save?.program.name;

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
    expect(storage.writes).toBe(0);
    vi.advanceTimersByTime(AUTOSAVE_QUIET_MS);
    expect(storage.writes).toBe(1);
    expect(savedName(storage)).toBe('B');
    expect(useAutosaveStore.getState().pending).toBe(false);
  });

  it('writes a stream of edits that never pauses at least every 2 s', () => {
    for (let t = 0; t < 2500; t += AUTOSAVE_QUIET_MS / 3) {
      rename(`at ${t}`);
      vi.advanceTimersByTime(AUTOSAVE_QUIET_MS / 3);
    }
    expect(storage.writes).toBe(1);
  });

  it('writes what is pending at once when the page is closed, and when it stops', () => {
    rename('Before closing');
    page.dispatchEvent(new Event('pagehide'));
    expect(savedName(storage)).toBe('Before closing');
    rename('Before stopping');
    stop();
    expect(savedName(storage)).toBe('Before stopping');
    expect(storage.writes).toBe(2);
  });

  it('does not write when nothing changed', () => {
    page.dispatchEvent(new Event('pagehide'));
    vi.advanceTimersByTime(5000);
    expect(storage.writes).toBe(0);
  });
});
