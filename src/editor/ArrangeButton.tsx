// The automatic layout's button, in the canvas's zoom and fit bar.
import { arrangeStates } from './canvasView';

export function ArrangeButton() {
  return (
    <button
      type="button"
      className="arrange-button"
      aria-label="Arrange states"
      aria-keyshortcuts="Shift+L"
      title="Arrange the states automatically (Shift+L); undo with Ctrl+Z"
      onClick={arrangeStates}
    >
      <span aria-hidden="true">⇶</span> Arrange
    </button>
  );
}
