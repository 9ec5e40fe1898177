// The state canvas with its React Flow provider and styles: one chunk, loaded by lazyParts.
import { ReactFlowProvider } from '@xyflow/react';
import { StateCanvas } from '../editor/StateCanvas';
import '../editor/editor.css';

export function StateCanvasPane() {
  return (
    <ReactFlowProvider>
      <StateCanvas />
    </ReactFlowProvider>
  );
}
