// Whichever dialog the UI store says is open.
import { useState } from 'react';
import { listLibrary } from '../store/programLibrary';
import { useProgramStore } from '../store/programStore';
import { useUiStore } from '../store/uiStore';
import { EXAMPLES, openExample, openFromLibrary, saveAs } from './fileActions';
import { HelpOverlay } from './HelpOverlay';
import { Modal } from '../ui/Modal';
import { SettingsDialog } from './SettingsDialog';

function OpenDialog({ onClose }: { onClose: () => void }) {
  const { entries, unreadable } = listLibrary(localStorage);
  return (
    <Modal title="Open a program" onClose={onClose} wide>
      <h3>Saved in this browser</h3>
      {entries.length === 0 && <p className="hint">Nothing saved yet: use Save as.</p>}
      <ul className="open-list">
        {entries.map((e) => (
          <li key={e.name}>
            <button type="button" onClick={() => openFromLibrary(e.name)}>
              {e.name}
            </button>
            <span className="hint"> saved {new Date(e.savedAt).toLocaleString()}</span>
          </li>
        ))}
        {unreadable.map((u) => (
          <li key={u.name} className="hint">
            {u.name}: cannot be read ({u.issues[0]?.path}: {u.issues[0]?.message})
          </li>
        ))}
      </ul>
      <h3>Examples</h3>
      <ul className="open-list">
        {EXAMPLES.map((x) => (
          <li key={x.file}>
            <button type="button" onClick={() => void openExample(x.file)}>
              {x.title}
            </button>
            <span className="hint"> {x.description}</span>
          </li>
        ))}
      </ul>
    </Modal>
  );
}

function SaveAsDialog({ onClose }: { onClose: () => void }) {
  const program = useProgramStore((s) => s.program);
  const docName = useProgramStore((s) => s.docName);
  const [name, setName] = useState(docName ?? program.name);
  return (
    <Modal title="Save as" onClose={onClose}>
      <form onSubmit={(e) => (e.preventDefault(), saveAs(name))}>
        <label className="field">
          <span className="field-label">Save under the name</span>
          <input type="text" value={name} onChange={(e) => setName(e.target.value)} />
        </label>
        <div className="button-row">
          <button type="submit" className="primary">
            Save
          </button>
          <button type="button" onClick={onClose}>
            Cancel
          </button>
        </div>
      </form>
    </Modal>
  );
}

export function Dialogs() {
  const dialog = useUiStore((s) => s.dialog);
  const close = useUiStore((s) => s.closeDialog);
  if (dialog === null) return null;
  if (dialog === 'open') return <OpenDialog onClose={close} />;
  if (dialog === 'saveAs') return <SaveAsDialog onClose={close} />;
  if (dialog === 'help') return <HelpOverlay onClose={close} />;
  if (dialog === 'settings') return <SettingsDialog onClose={close} />;
  return (
    <Modal title={`Cannot import ${dialog.fileName}`} onClose={close} wide>
      <p>
        The file has {dialog.issues.length} problem{dialog.issues.length === 1 ? '' : 's'}. Your open program was not changed.
      </p>
      <ul className="import-issues" aria-label="Import problems">
        {dialog.issues.map((i, k) => (
          <li key={k}>
            <code>{i.path}</code> {i.message}
          </li>
        ))}
      </ul>
      <div className="button-row">
        <button type="button" className="primary" onClick={close}>
          OK
        </button>
      </div>
    </Modal>
  );
}
