// Never lose work: restore the autosaved program at start-up, then save it after every change.
import { create } from 'zustand';
import { AUTOSAVE_KEY, forgetStoredParts, readAutosave, STATE_PART_PREFIX, writeAutosave, type KeyValueStorage } from './autosaveStorage';
import { useProgramStore } from './programStore';
import { useUiStore } from './uiStore';

/**
 * Restores the last session's program (not undoable: it is where this session starts). Returns false
 * on a first visit (nothing was ever autosaved), true when there was something, readable or not.
 */
export function restoreAutosave(storage: KeyValueStorage): boolean {
  const { save, issues } = readAutosave(storage);
  if (save) useProgramStore.getState().restore(save.program, save.docName);
  if (issues.length > 0)
    useUiStore
      .getState()
      .notify(`The autosaved program could not be read (${issues[0].path}: ${issues[0].message}); it is kept aside and a new program was started.`, 'error');
  return save !== null || issues.length > 0;
}

/** Whether an edit is waiting to be written (the top bar's `data-autosave` says so). */
export const useAutosaveStore = create<{ pending: boolean }>()(() => ({ pending: false }));

/** How long after the last change the program is written, and the longest a stream of changes (a drag) waits. */
export const AUTOSAVE_QUIET_MS = 300;
const AUTOSAVE_MAX_WAIT_MS = 2000;

/**
 * Writes the program after every change: once the edits pause for `AUTOSAVE_QUIET_MS` (a drag's
 * steps or a burst of edits are written once; writing a large program costs several ms, too much
 * for every click), at the latest `AUTOSAVE_MAX_WAIT_MS` after the first unsaved one, and at once when
 * the page is hidden or closed. Returns the stop function (which writes what is pending). When
 * another tab writes the autosave, this one stops trusting which state parts are stored.
 */
export function startAutosave(storage: KeyValueStorage, page: EventTarget = window): () => void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let firstUnsaved = 0;
  const write = () => {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    if (!useAutosaveStore.getState().pending) return;
    const { program, docName } = useProgramStore.getState();
    try {
      writeAutosave(storage, { program, docName });
    } catch (e) {
      useUiStore.getState().notify(`Autosave failed: ${(e as Error).message}. Export the program to keep it.`, 'error');
    }
    useAutosaveStore.setState({ pending: false });
  };
  const unsubscribe = useProgramStore.subscribe((state, prev) => {
    if (state.program === prev.program && state.docName === prev.docName) return;
    const now = Date.now();
    if (!useAutosaveStore.getState().pending) firstUnsaved = now;
    useAutosaveStore.setState({ pending: true });
    if (timer !== null) clearTimeout(timer);
    timer = setTimeout(write, Math.max(0, Math.min(AUTOSAVE_QUIET_MS, firstUnsaved + AUTOSAVE_MAX_WAIT_MS - now)));
  });
  // visibilitychange is fired at the document and bubbles to the window
  const onHide = () => typeof document !== 'undefined' && document.visibilityState === 'hidden' && write();
  const onOtherTab = (e: Event) => {
    const key = (e as StorageEvent).key;
    if (key === null || key === AUTOSAVE_KEY || key.startsWith(STATE_PART_PREFIX)) forgetStoredParts(storage);
  };
  page.addEventListener('pagehide', write);
  page.addEventListener('visibilitychange', onHide);
  page.addEventListener('storage', onOtherTab);
  return () => {
    unsubscribe();
    page.removeEventListener('pagehide', write);
    page.removeEventListener('visibilitychange', onHide);
    page.removeEventListener('storage', onOtherTab);
    write();
  };
}
