import { ReactFlowProvider } from '@xyflow/react';
import { StateCanvas } from '../editor/StateCanvas';
import '../editor/editor.css';
import { Inspector } from '../inspector/Inspector';
import { BlockPicker } from '../picker/BlockPicker';
import { RobotOverlay } from '../robots/ui/RobotOverlay';
import { Simulator } from '../sim/Simulator';
import { restoreAutosave, startAutosave } from '../store/autosave';
import { Dialogs } from './Dialogs';
import { openWelcomeExample } from './fileActions';
import { ErrorBanner } from './ErrorBanner';
import { Notice } from './Notice';
import { SplitPanes } from './SplitPanes';
import { StatusBar } from './StatusBar';
import { TopBar } from './TopBar';
import { PlaybackControls } from '../playback/PlaybackControls';
import { PlaybackPanel } from '../playback/PlaybackPanel';
import { useFileDrop } from './useFileDrop';
import { useShortcuts } from './useShortcuts';
import { useSolverLoop } from './useSolverLoop';

let persistence: (() => void) | null = null;
/** Restores the autosaved program (or opens the welcome example on a first visit) before the first render, then autosaves every change. */
function startPersistence() {
  if (persistence) return;
  if (!restoreAutosave(localStorage)) void openWelcomeExample();
  persistence = startAutosave(localStorage);
}

export function App() {
  startPersistence();
  useSolverLoop();
  useShortcuts();
  const fileOver = useFileDrop();
  return (
    <div className="app">
      <TopBar playControls={<PlaybackControls />} />
      <main className="workspace">
        <SplitPanes
          panes={[
            {
              id: 'sim',
              label: 'simulator',
              initial: 3.4,
              min: 260,
              node: (
                <div className="sim-column">
                  <div className="sim-pane">
                    <Simulator />
                    <RobotOverlay />
                    <ErrorBanner />
                  </div>
                  <PlaybackPanel />
                </div>
              ),
            },
            { id: 'picker', label: 'block picker', initial: 1.5, min: 160, node: <BlockPicker /> },
            { id: 'canvas', label: 'state canvas', initial: 5, min: 320, node: <ReactFlowProvider><StateCanvas /></ReactFlowProvider> },
            { id: 'inspector', label: 'inspector', initial: 2.3, min: 230, node: <Inspector /> },
          ]}
        />
      </main>
      <StatusBar />
      <Notice />
      <Dialogs />
      {fileOver && <div className="file-drop-overlay">Drop a .brio.json file to import it</div>}
    </div>
  );
}
