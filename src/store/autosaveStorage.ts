// The autosave of the open program in localStorage, written in parts: the program without its
// states under AUTOSAVE_KEY, and each state's JSON under a key named by the state and a hash of
// that text. An edit writes the states it changed and the small rest, not the whole program (a
// 200-state program is 400 KB: a 1 MB string and several ms of the click's frame, per edit).
// Read back as one program and validated like an import; an autosave of one key (before parts)
// is read as it was and rewritten in parts.
import { jsonOnce } from '../program/jsonOnce';
import { parseProgramValue } from '../program/parseProgram';
import type { FileIssue } from '../program/issues';
import type { Program, ProgramState } from '../program/types';

export type KeyValueStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem' | 'key'> & { readonly length: number };
export type Autosave = { program: Program; docName: string | null };

export const AUTOSAVE_KEY = 'brio.autosave';
/** Where an autosave that could not be read is kept, whole, so it is never silently thrown away. */
export const BROKEN_AUTOSAVE_KEY = 'brio.autosave.unreadable';
export const STATE_PART_PREFIX = 'brio.autosave.state.';

/** A 53-bit hash of `text` in base 36 (two multiplicative lanes, mixed): names a state's text. */
function hash53(text: string): string {
  let [a, b] = [0x9e3779b9, 0x85ebca6b];
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    a = Math.imul(a ^ c, 0x01000193);
    b = Math.imul(b ^ c, 0x5bd1e995);
  }
  a = Math.imul(a ^ (a >>> 15), 0x2c1b3c6d) ^ Math.imul(b ^ (b >>> 13), 0x297a2d39);
  b = Math.imul(b ^ (b >>> 16), 0x27d4eb2f) ^ Math.imul(a ^ (a >>> 12), 0x165667b1);
  return ((b & 0x1fffff) * 2 ** 32 + (a >>> 0)).toString(36);
}

const partKeys = new WeakMap<ProgramState, string>();
/** The key of a state's part: its id and the hash of its text (made once per state object). */
function partKey(state: ProgramState): string {
  let key = partKeys.get(state);
  if (key === undefined) partKeys.set(state, (key = `${STATE_PART_PREFIX}${state.id}.${hash53(jsonOnce(state))}`));
  return key;
}

/** The parts this page knows to be in each storage: written by it, or read at start-up. */
const storedParts = new WeakMap<KeyValueStorage, Set<string>>();

/**
 * Writes the parts not stored yet, then the rest of the program naming them, then removes the parts
 * it no longer names. A write cut short (storage full) leaves the previous autosave whole.
 */
export function writeAutosave(storage: KeyValueStorage, save: Autosave): void {
  const stored = storedParts.get(storage) ?? new Set<string>();
  storedParts.set(storage, stored);
  const keys = save.program.states.map(partKey);
  save.program.states.forEach((state, i) => {
    if (stored.has(keys[i])) return;
    storage.setItem(keys[i], jsonOnce(state));
    stored.add(keys[i]);
  });
  storage.setItem(AUTOSAVE_KEY, JSON.stringify({ ...save, program: { ...save.program, states: keys }, stateParts: true }));
  const named = new Set(keys);
  for (const key of stored)
    if (!named.has(key)) {
      storage.removeItem(key);
      stored.delete(key);
    }
}

/** Another page wrote the autosave (a second tab): its parts are not ours to trust or remove; the next write writes every part. */
export function forgetStoredParts(storage: KeyValueStorage): void {
  storedParts.delete(storage);
}

/** Removes the state parts the autosave does not name (left by another tab, or by a write cut short). */
function removeStrayParts(storage: KeyValueStorage, named: Set<string>): void {
  const stray: string[] = [];
  for (let i = 0; i < storage.length; i++) {
    const key = storage.key(i);
    if (key?.startsWith(STATE_PART_PREFIX) && !named.has(key)) stray.push(key);
  }
  stray.forEach((key) => storage.removeItem(key));
}

const parseOr = (text: string, fallback: unknown): unknown => {
  try {
    return JSON.parse(text);
  } catch {
    return fallback;
  }
};

/** The autosaved program; an unreadable one is kept whole under BROKEN_AUTOSAVE_KEY and reported. */
export function readAutosave(storage: KeyValueStorage): { save: Autosave | null; issues: FileIssue[] } {
  const text = storage.getItem(AUTOSAVE_KEY);
  if (text === null) return { save: null, issues: [] };
  const raw = parseOr(text, {}) as { program?: { states?: unknown }; docName?: unknown; stateParts?: unknown };
  const inParts = raw.stateParts === true && Array.isArray(raw.program?.states);
  const keys: unknown[] = inParts ? (raw.program!.states as unknown[]) : [];
  const missing: FileIssue[] = [];
  const states = keys.map((key, i) => {
    const part = typeof key === 'string' && key.startsWith(STATE_PART_PREFIX) ? storage.getItem(key) : null;
    if (part === null) missing.push({ path: `$.states[${i}]`, message: `its saved text (${String(key)}) is not in the browser's storage` });
    return part === null ? null : parseOr(part, part);
  });
  const program = inParts ? { ...raw.program, states } : raw.program;
  const parsed = missing.length > 0 ? null : parseProgramValue(program);
  if (!parsed?.ok) {
    storage.setItem(BROKEN_AUTOSAVE_KEY, inParts ? JSON.stringify({ program, docName: raw.docName }) : text);
    return { save: null, issues: parsed ? parsed.issues : missing };
  }
  const named = new Set(keys as string[]);
  removeStrayParts(storage, named);
  storedParts.set(storage, named);
  const save = { program: parsed.program, docName: typeof raw.docName === 'string' ? raw.docName : null };
  // an autosave of one key, or states whose text reads back differently: written in parts now, so
  // the first edit writes only what it changes
  try {
    if (!parsed.program.states.every((state) => named.has(partKey(state)))) writeAutosave(storage, save);
  } catch {
    // storage full: the autosave read is whole as it is, and the next edit's write reports the problem
  }
  return { save, issues: [] };
}
