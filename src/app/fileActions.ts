// New / Open / Save / Save as / Export / Import and the examples: what the file menu and the
// drop zone do. Import never touches the open program when the file has problems.
import { downloadText, fileStem } from '../playback/download';
import { newProgram } from '../program/newProgram';
import { parseProgram } from '../program/parseProgram';
import type { Program } from '../program/types';
import { openProgram, setDocName, startWithProgram } from '../store/documentActions';
import { listLibrary, saveToLibrary } from '../store/programLibrary';
import { selectDocumentName, useProgramStore } from '../store/programStore';
import { useSelectionStore } from '../store/selectionStore';
import { useUiStore } from '../store/uiStore';

export const EXAMPLES = [
  { file: 'kiosk.brio.json', title: 'Kiosk (Pepper)', description: 'Idle liveliness; greets a person who approaches' },
  { file: 'cobot.brio.json', title: 'Cobot keyframes (Panda)', description: 'Gripper waypoints with timed transitions' },
];

const ui = () => useUiStore.getState();

function open(program: Program, docName: string | null, message: string) {
  openProgram(program, docName);
  useSelectionStore.getState().select(null);
  ui().closeDialog();
  ui().notify(message);
}

export function newDocument(): void {
  open(newProgram(useProgramStore.getState().program.robot), null, 'New program (Undo brings the previous one back).');
}

export function openFromLibrary(name: string): void {
  const entry = listLibrary(localStorage).entries.find((e) => e.name === name);
  if (!entry) return ui().notify(`“${name}” is no longer in the library.`, 'error');
  open(entry.program, name, `Opened “${name}”.`);
}

export function saveDocument(): void {
  const { docName } = useProgramStore.getState();
  if (!docName) return ui().openDialog('saveAs');
  saveAs(docName);
}

export function saveAs(name: string): void {
  const trimmed = name.trim();
  if (!trimmed) return ui().notify('Give the program a name to save it under.', 'error');
  try {
    saveToLibrary(localStorage, trimmed, useProgramStore.getState().program);
  } catch (e) {
    return ui().notify(`Could not save: ${(e as Error).message}. Export the program to keep it.`, 'error');
  }
  setDocName(trimmed);
  ui().closeDialog();
  ui().notify(`Saved as “${trimmed}”.`);
}

/** The export's file name: the name the program was saved under, else its own. */
function exportFileName(name: string): string {
  return `${fileStem(name).toLowerCase()}.brio.json`;
}

export function exportProgram(): void {
  const store = useProgramStore.getState();
  downloadText(exportFileName(selectDocumentName(store)), `${JSON.stringify(store.program, null, 2)}\n`, 'application/json');
}

export function importText(text: string, fileName: string): boolean {
  const result = parseProgram(text);
  if (!result.ok) {
    ui().openDialog({ kind: 'importErrors', fileName, issues: result.issues });
    return false;
  }
  open(result.program, null, result.migratedFrom !== null ? `Imported ${fileName} (upgraded from version ${result.migratedFrom}).` : `Imported ${fileName}.`);
  return true;
}

export async function importFile(file: File): Promise<boolean> {
  try {
    return importText(await file.text(), file.name);
  } catch (e) {
    ui().openDialog({ kind: 'importErrors', fileName: file.name, issues: [{ path: '$', message: `could not read the file: ${(e as Error).message}` }] });
    return false;
  }
}

/** Fetches and parses a shipped example; shows what is wrong when it cannot. */
async function loadExample(file: string): Promise<Program | null> {
  try {
    const res = await fetch(`${import.meta.env.BASE_URL}examples/${file}`);
    if (!res.ok) throw new Error(`HTTP ${res.status}`);
    const parsed = parseProgram(await res.text());
    if (parsed.ok) return parsed.program;
    ui().openDialog({ kind: 'importErrors', fileName: file, issues: parsed.issues });
  } catch (e) {
    ui().notify(`Could not load the example ${file}: ${(e as Error).message}`, 'error');
  }
  return null;
}

export async function openExample(file: string): Promise<void> {
  const program = await loadExample(file);
  if (program) open(program, null, `Opened the ${program.name} example.`);
}

/** The example a first visit (nothing autosaved) starts with; not undoable, as a restored autosave. */
export const WELCOME_EXAMPLE = 'cobot.brio.json';

/** First visit: open the welcome example, unless the designer has already changed the program. */
export async function openWelcomeExample(): Promise<void> {
  const before = useProgramStore.getState().program;
  const program = await loadExample(WELCOME_EXAMPLE);
  if (!program || useProgramStore.getState().program !== before) return;
  startWithProgram(program);
  ui().notify(`Welcome! This is the ${program.name} example: press Play to run it. File → New starts an empty program.`);
}
