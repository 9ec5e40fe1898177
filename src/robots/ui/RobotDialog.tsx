// Robot settings: pick a preset, bring your own URDF (file, folder or zip, or edit the text with
// live validation), and set the root bounds. Every choice goes into the program.
import { useEffect, useRef, useState } from 'react';
import { useDialogFocus } from '../../ui/useDialogFocus';
import { setRobot, setRootBounds } from '../../store/documentActions';
import { useProgramStore } from '../../store/programStore';
import { useRobotStore } from '../../store/robotStore';
import { PresetPicker } from './PresetPicker';
import { RootBoundsEditor } from './RootBoundsEditor';
import { UrdfEditor } from './UrdfEditor';
import { useUrdfValidation } from './useUrdfValidation';
import './robots.css';

export function RobotDialog({ onClose }: { onClose: () => void }) {
  const program = useProgramStore((s) => s.program);
  const current = 'preset' in program.robot ? program.robot.preset : null;
  const loadedUrdf = useRobotStore((s) => s.urdf);
  const loadedName = useRobotStore((s) => s.name);
  const [text, setText] = useState(loadedUrdf ?? '');
  // The name typed or taken from an opened file; empty means the URDF's own <robot name> (shown as the
  // placeholder), never the previous preset's name.
  const [name, setName] = useState(current === null ? loadedName : '');
  const typedName = useRef(false);
  const [openError, setOpenError] = useState<string | null>(null);
  const verdict = useUrdfValidation(text);
  const fileInput = useRef<HTMLInputElement>(null);
  const folderInput = useRef<HTMLInputElement>(null);

  const dialog = useRef<HTMLDivElement>(null);
  const onKeyDown = useDialogFocus(dialog, onClose, ['[role="radio"][aria-checked="true"]', '[role="radio"]']);
  useEffect(() => folderInput.current?.setAttribute('webkitdirectory', ''), []);

  const pickPreset = (id: string) => {
    setRobot({ preset: id });
    onClose();
  };

  const openFiles = async (list: FileList | null) => {
    if (!list?.length) return;
    setOpenError(null);
    try {
      const { openRobotFiles } = await import('../openRobotFiles'); // with its zip reader
      const opened = await openRobotFiles([...list], (bytes) => URL.createObjectURL(new Blob([bytes as BlobPart])));
      const store = useRobotStore.getState();
      for (const url of store.userFiles.values()) URL.revokeObjectURL(url);
      store.setUserFiles(opened.files);
      setText(opened.urdf);
      setName(opened.name);
      typedName.current = true;
    } catch (e) {
      setOpenError(e instanceof Error ? e.message : String(e));
    }
  };

  const urdfName = verdict.state === 'valid' && verdict.info.name.trim() ? verdict.info.name : 'my robot';
  const editText = (next: string) => {
    setText(next);
    if (!typedName.current) setName('');
  };
  const useText = () => {
    setRobot({ urdf: text, name: name.trim() || urdfName });
    onClose();
  };

  return (
    <div className="robot-dialog-backdrop" onMouseDown={(e) => e.target === e.currentTarget && onClose()}>
      <div ref={dialog} className="robot-dialog" role="dialog" aria-modal="true" aria-labelledby="robot-dialog-title" onKeyDown={onKeyDown}>
        <header>
          <h2 id="robot-dialog-title">Robot</h2>
          <span className="spacer" />
          <button type="button" className="secondary" onClick={onClose}>
            Close
          </button>
        </header>
        <div className="robot-dialog-body">
          <div className="robot-dialog-side">
            <div>
              <p className="robot-section-title">Presets</p>
              <PresetPicker current={current} onPick={pickPreset} />
            </div>
            <div>
              <p className="robot-section-title">Your own robot</p>
              <div className="robot-actions">
                <button type="button" onClick={() => fileInput.current?.click()}>
                  Open URDF or zip…
                </button>
                <button type="button" onClick={() => folderInput.current?.click()}>
                  Open folder…
                </button>
              </div>
              <input
                ref={fileInput}
                type="file"
                accept=".urdf,.xml,.zip"
                multiple
                hidden
                aria-label="URDF or zip file"
                onChange={(e) => void openFiles(e.target.files)}
              />
              <input ref={folderInput} type="file" hidden aria-label="Robot folder" onChange={(e) => void openFiles(e.target.files)} />
              {openError && (
                <div className="root-bounds-error" role="alert">
                  {openError}
                </div>
              )}
            </div>
            <RootBoundsEditor bounds={program.rootBounds} onChange={setRootBounds} />
          </div>
          <div className="robot-dialog-main">
            <p className="robot-section-title">URDF</p>
            <UrdfEditor text={text} onChange={editText} verdict={verdict} />
            <div className="urdf-footer">
              <label htmlFor="robot-name">Name</label>
              <input
                id="robot-name"
                className="robot-name"
                value={name}
                placeholder={urdfName}
                onChange={(e) => {
                  typedName.current = e.target.value.trim() !== '';
                  setName(e.target.value);
                }}
              />
              <span className="spacer" />
              <button type="button" className="primary" disabled={verdict.state !== 'valid'} onClick={useText}>
                Use this URDF
              </button>
            </div>
          </div>
        </div>
      </div>
    </div>
  );
}
