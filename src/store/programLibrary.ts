// Named programs kept in the browser (Save / Save as / Open), as program JSON in localStorage; every
// read is validated like an import. The open program's autosave is autosaveStorage's.
import { parseProgramValue } from '../program/parseProgram';
import type { Program } from '../program/types';
import type { FileIssue } from '../program/issues';
import type { KeyValueStorage } from './autosaveStorage';

export const LIBRARY_KEY = 'brio.library';

export type LibraryEntry = { name: string; savedAt: string; program: Program };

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
