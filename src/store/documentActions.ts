// What the studio's controls do to the program as a whole: its name, settings and robot, undo and
// redo, and replacing it (New, Open, Import, an example). Like programActions.ts, the one way the UI
// changes the program store.
import type { Program, ProgramRobot } from '../program/types';
import { selectHasRun, usePlaybackStore } from './playbackStore';
import { useProgramStore } from './programStore';

const store = () => useProgramStore.getState();

export const undo = () => store().undo();
export const redo = () => store().redo();

/** The program's own name, typed in the top bar (quick typing merges into one undo step). */
export const renameProgram = (name: string) => store().setName(name);

export const setRobot = (robot: ProgramRobot) => store().setRobot(robot);

export function setRootBounds(rootBounds: Program['rootBounds']): void {
  store().apply({ ...store().program, rootBounds }, 'root-bounds');
}

/** The liveliness seed (a whole number). */
export function setSeed(seed: number): void {
  store().apply({ ...store().program, settings: { seed: Math.round(seed) } }, 'seed');
}

/**
 * Opens a whole program in place of the current one (undoable); `docName` is its library name, if
 * any. A run of the program it replaces is stopped first: the new program starts at rest.
 */
export function openProgram(program: Program, docName: string | null): void {
  const playback = usePlaybackStore.getState();
  if (selectHasRun(playback)) playback.send({ type: 'stop' });
  store().replace(program, docName);
}

/** Starts the session with `program`, history forgotten (not undoable: where the session begins). */
export const startWithProgram = (program: Program) => store().restore(program, null);

/** The name the program is now saved under in the library. */
export const setDocName = (docName: string | null) => store().setDocName(docName);
