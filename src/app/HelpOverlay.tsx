// The help overlay: how to build a program, and every keyboard shortcut.
import { Modal } from '../ui/Modal';
import { SHORTCUTS } from './shortcuts';

export function HelpOverlay({ onClose }: { onClose: () => void }) {
  return (
    <Modal title="Help and shortcuts" onClose={onClose} wide>
      <p>
        Drag a <strong>State</strong> from the block picker onto the canvas, then drag Behavior Properties into it. Earlier properties weigh more; groups scale
        their properties by priority. Drag from a state’s right handle to another state to add a transition, then set its trigger (timed or an event) and blend
        in the inspector. Your work is saved in this browser on every change.
      </p>
      <table className="shortcut-table">
        <thead>
          <tr>
            <th scope="col">Keys</th>
            <th scope="col">Does</th>
          </tr>
        </thead>
        <tbody>
          {SHORTCUTS.map((s) => (
            <tr key={s.keys}>
              <td>
                <kbd>{s.keys}</kbd>
              </td>
              <td>{s.does}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </Modal>
  );
}
