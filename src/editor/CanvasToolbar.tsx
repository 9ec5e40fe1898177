// The canvas's own toolbar (top right): the automatic layout.
import { Panel } from '@xyflow/react';
import { arrangeStates } from './canvasView';

export function CanvasToolbar() {
  return (
    <Panel position="top-right" className="canvas-toolbar">
      <button type="button" aria-label="Arrange states" aria-keyshortcuts="Shift+L" title="Arrange the states automatically (Shift+L); undo with Ctrl+Z" onClick={arrangeStates}>
        <span aria-hidden="true">⇶ </span>Arrange
      </button>
    </Panel>
  );
}
