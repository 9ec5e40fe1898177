// The top bar: program name, robot (the robots' own button and dialog), undo/redo, the play controls (slot), settings, File, help.
import type { ReactNode } from 'react';
import { RobotButton } from '../robots/ui/RobotButton';
import { useAutosaveStore } from '../store/autosave';
import { redo, renameProgram, undo } from '../store/documentActions';
import { selectCanRedo, selectCanUndo, useProgramStore } from '../store/programStore';
import { useUiStore } from '../store/uiStore';
import { FileMenu } from './FileMenu';

/** `playControls`: the playback engineer's controls go here. */
export function TopBar({ playControls }: { playControls?: ReactNode }) {
  const name = useProgramStore((s) => s.program.name);
  const docName = useProgramStore((s) => s.docName);
  const canUndo = useProgramStore(selectCanUndo);
  const canRedo = useProgramStore(selectCanRedo);
  const openDialog = useUiStore((s) => s.openDialog);
  const saving = useAutosaveStore((s) => s.pending);
  return (
    <header className="top-bar">
      <span className="brand" aria-label="Brio">
        Brio
      </span>
      <FileMenu />
      <input className="program-name-input" aria-label="Program name" value={name} onChange={(e) => renameProgram(e.target.value)} />
      <span className="doc-state hint" data-autosave={saving ? 'pending' : 'saved'}>
        {docName && <span aria-live="polite">saved as “{docName}” · </span>}
        autosaved
      </span>
      <RobotButton />
      <div className="button-group" role="group" aria-label="History">
        <button type="button" aria-label="Undo" aria-keyshortcuts="Control+Z" title="Undo (Ctrl+Z)" disabled={!canUndo} onClick={undo}>
          ↶
        </button>
        <button type="button" aria-label="Redo" aria-keyshortcuts="Control+Shift+Z" title="Redo (Ctrl+Shift+Z)" disabled={!canRedo} onClick={redo}>
          ↷
        </button>
      </div>
      <div className="play-controls" role="group" aria-label="Playback">
        {playControls}
      </div>
      <span className="spacer" />
      <button type="button" aria-label="Program settings" onClick={() => openDialog('settings')}>
        ⚙ Settings
      </button>
      <button type="button" aria-label="Help and shortcuts" aria-keyshortcuts="?" onClick={() => openDialog('help')}>
        ?
      </button>
    </header>
  );
}
