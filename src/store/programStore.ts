// The program being edited, with undo/redo over every edit. Edits are the pure functions of
// src/program/*Edits.ts, called by the actions (programActions.ts, documentActions.ts); a refused
// edit changes nothing and shows its reason as a notice. A gesture (a drag) applies every change at
// once, so the solver follows live, and commits them together as one undo step.
import { create } from 'zustand';
import { newProgram } from '../program/newProgram';
import { isRefusal, type EditResult } from '../program/stateEdits';
import type { Program, ProgramRobot } from '../program/types';
import { useUiStore } from './uiStore';

export const HISTORY_LIMIT = 200;
/** Edits with the same key within this many ms merge into one undo step (typing, dragging a slider). */
export const COALESCE_MS = 1000;

export type ProgramStore = {
  program: Program;
  past: Program[];
  future: Program[];
  /** The name the program is saved under in the local library (null: never saved). */
  docName: string | null;
  lastEdit: { key: string; at: number } | null;
  /** Counts whole-program replacements (New, Open, Import, undo past one): the canvas re-fits its view. */
  loads: number;
  /** The gesture in progress (between `beginGesture` and `commitGesture`): the program when it began. */
  gesture: { before: Program } | null;
  /** Applies an edit's result: a new program is committed (undoable), a refusal is shown. */
  apply: (result: EditResult, key?: string) => boolean;
  /** Replaces the whole program (New, Open, Import, example); undoable. */
  replace: (program: Program, docName: string | null) => void;
  /** Replaces the whole program and forgets the history: where a session starts (the autosave, the welcome example). */
  restore: (program: Program, docName: string | null) => void;
  /** Starts a gesture: the edits until `commitGesture` apply at once but make one undo step together. */
  beginGesture: () => void;
  /** Ends the gesture: its edits become a single undo step (none when it changed nothing). */
  commitGesture: () => void;
  setDocName: (docName: string | null) => void;
  setRobot: (robot: ProgramRobot) => void;
  setName: (name: string) => void;
  undo: () => void;
  redo: () => void;
};

/** What the open program is called: the name it was saved under, else its own name (file names use it). */
export const selectDocumentName = (s: Pick<ProgramStore, 'docName' | 'program'>) => s.docName ?? s.program.name;

export const useProgramStore = create<ProgramStore>()((set, get) => ({
  program: newProgram(),
  past: [],
  future: [],
  docName: null,
  lastEdit: null,
  loads: 0,
  gesture: null,
  apply: (result, key) => {
    if (isRefusal(result)) {
      useUiStore.getState().notify(result.refused, 'error');
      return false;
    }
    const { program, past, lastEdit, gesture } = get();
    if (result === program) return true;
    if (gesture) {
      set({ program: result, future: [], lastEdit: null }); // the gesture's commit records its undo step
      return true;
    }
    const now = Date.now();
    const merge = key !== undefined && lastEdit?.key === key && now - lastEdit.at < COALESCE_MS && past.length > 0;
    set({ program: result, past: merge ? past : [...past, program].slice(-HISTORY_LIMIT), future: [], lastEdit: key ? { key, at: now } : null });
    return true;
  },
  replace: (program, docName) => {
    get().commitGesture();
    get().apply(program);
    set({ docName, loads: get().loads + 1 });
  },
  restore: (program, docName) => set((s) => ({ program, docName, past: [], future: [], lastEdit: null, gesture: null, loads: s.loads + 1 })),
  beginGesture: () => {
    get().commitGesture(); // one left open (its release never came) ends here
    set({ gesture: { before: get().program } });
  },
  commitGesture: () => {
    const { gesture, program, past } = get();
    if (!gesture) return;
    const changed = program !== gesture.before;
    set({ gesture: null, ...(changed && { past: [...past, gesture.before].slice(-HISTORY_LIMIT), lastEdit: null }) });
  },
  setDocName: (docName) => set({ docName }),
  setRobot: (robot) => get().apply({ ...get().program, robot }),
  setName: (name) => get().apply({ ...get().program, name }, 'program-name'),
  undo: () => {
    get().commitGesture();
    const { past, program, future } = get();
    if (past.length === 0) return;
    set({ program: past[past.length - 1], past: past.slice(0, -1), future: [program, ...future], lastEdit: null });
  },
  redo: () => {
    get().commitGesture();
    const { past, program, future } = get();
    if (future.length === 0) return;
    set({ program: future[0], past: [...past, program], future: future.slice(1), lastEdit: null });
  },
}));

export const selectCanUndo = (s: ProgramStore) => s.past.length > 0;
export const selectCanRedo = (s: ProgramStore) => s.future.length > 0;
