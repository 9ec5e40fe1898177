// Programs kept in the browser: the autosave of the open program, and named programs (Save / Save
// as / Open). Stored as program JSON in localStorage; every read is validated like an import.
import { parseProgramValue } from '../program/parseProgram';
import { jsonOnce } from '../program/jsonOnce';
import type { Program } from '../program/types';
import type { FileIssue } from '../program/issues';

export type KeyValueStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

export const AUTOSAVE_KEY = 'brio.autosave';
/** Where an autosave that could not be read is kept, so it is never silently thrown away. */
export const BROKEN_AUTOSAVE_KEY = 'brio.autosave.unreadable';
export const LIBRARY_KEY = 'brio.library';

export type Autosave = { program: Program; docName: string | null };
export type LibraryEntry = { name: string; savedAt: string; program: Program };

const STATES_PLACEHOLDER = '\u0000brio:states\u0000';

/** `JSON.stringify(save)`, with each unchanged state's text reused. */
export function autosaveText(save: Autosave): string {
  const states = save.program.states.map(jsonOnce);
  const shell = JSON.stringify({ ...save, program: { ...save.program, states: STATES_PLACEHOLDER } });
  // a key and its value: no string value can hold this text (its quotes would be escaped)
  const slot = `"states":${JSON.stringify(STATES_PLACEHOLDER)}`;
  const at = shell.indexOf(slot);
  return `${shell.slice(0, at)}"states":[${states.join(',')}]${shell.slice(at + slot.length)}`;
}

export function writeAutosave(storage: KeyValueStorage, save: Autosave): void {
  storage.setItem(AUTOSAVE_KEY, autosaveText(save));
}

/** The autosaved program; an unreadable one is moved aside and reported. */
export function readAutosave(storage: KeyValueStorage): { save: Autosave | null; issues: FileIssue[] } {
  const text = storage.getItem(AUTOSAVE_KEY);
  if (text === null) return { save: null, issues: [] };
  let raw: { program?: unknown; docName?: unknown };
  try {
    raw = JSON.parse(text);
  } catch (e) {
    raw = {};
    void e;
  }
  const parsed = parseProgramValue(raw.program);
  if (!parsed.ok) {
    storage.setItem(BROKEN_AUTOSAVE_KEY, text);
    return { save: null, issues: parsed.issues };
  }
  return { save: { program: parsed.program, docName: typeof raw.docName === 'string' ? raw.docName : null }, issues: [] };
}

function readLibraryRaw(storage: KeyValueStorage): Record<string, { savedAt: string; program: unknown }> {
  try {
    const value = JSON.parse(storage.getItem(LIBRARY_KEY) ?? '{}');
    return typeof value === 'object' && value !== null ? value : {};
  } catch {
    return {};
  }
}

/** Saved programs, newest first; entries that no longer validate are listed with their problems. */
export function listLibrary(storage: KeyValueStorage): { entries: LibraryEntry[]; unreadable: { name: string; issues: FileIssue[] }[] } {
  const entries: LibraryEntry[] = [];
  const unreadable: { name: string; issues: FileIssue[] }[] = [];
  for (const [name, entry] of Object.entries(readLibraryRaw(storage))) {
    const parsed = parseProgramValue(entry?.program);
    if (parsed.ok) entries.push({ name, savedAt: String(entry.savedAt), program: parsed.program });
    else unreadable.push({ name, issues: parsed.issues });
  }
  entries.sort((a, b) => b.savedAt.localeCompare(a.savedAt));
  return { entries, unreadable };
}

export function saveToLibrary(storage: KeyValueStorage, name: string, program: Program, now = new Date()): void {
  const library = readLibraryRaw(storage);
  library[name] = { savedAt: now.toISOString(), program };
  storage.setItem(LIBRARY_KEY, JSON.stringify(library));
}

export function deleteFromLibrary(storage: KeyValueStorage, name: string): void {
  const library = readLibraryRaw(storage);
  delete library[name];
  storage.setItem(LIBRARY_KEY, JSON.stringify(library));
}
