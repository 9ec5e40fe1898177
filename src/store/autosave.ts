// Never lose work: restore the autosaved program at start-up, then save it on every change.
import { readAutosave, writeAutosave, type KeyValueStorage } from './programLibrary';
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

/** Writes the program on every change; returns the unsubscribe function. */
export function startAutosave(storage: KeyValueStorage): () => void {
  return useProgramStore.subscribe((state, prev) => {
    if (state.program === prev.program && state.docName === prev.docName) return;
    try {
      writeAutosave(storage, { program: state.program, docName: state.docName });
    } catch (e) {
      useUiStore.getState().notify(`Autosave failed: ${(e as Error).message}. Export the program to keep it.`, 'error');
    }
  });
}
