import { Inspector } from '../inspector/Inspector';
import { BlockPicker } from '../picker/BlockPicker';
import { RobotOverlay } from '../robots/ui/RobotOverlay';
import { restoreAutosave, startAutosave } from '../store/autosave';
import { openWelcomeExample } from './fileActions';
import { useUiStore } from '../store/uiStore';
import { ErrorBanner } from './ErrorBanner';
import { LazyDialogs, LazySimulator, LazyStateCanvas } from './lazyParts';
import { Notice } from './Notice';
import { SplitPanes } from './SplitPanes';
import { StatusBar } from './StatusBar';
import { TopBar } from './TopBar';
import { LinkStopButton } from '../link/ui/LinkStopButton';
import { PlaybackControls } from '../playback/ui/PlaybackControls';
import { PlaybackPanel } from '../playback/ui/PlaybackPanel';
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
  const dialogOpen = useUiStore((s) => s.dialog !== null);
  return (
    <div className="app">
      <TopBar
        playControls={
          <>
            <PlaybackControls />
            <LinkStopButton />
          </>
        }
      />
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
                    <LazySimulator />
                    <RobotOverlay />
                    <ErrorBanner />
                  </div>
                  <PlaybackPanel />
                </div>
              ),
            },
            { id: 'picker', label: 'block picker', initial: 1.5, min: 160, node: <BlockPicker /> },
            { id: 'canvas', label: 'state canvas', initial: 5, min: 320, node: <LazyStateCanvas /> },
            { id: 'inspector', label: 'inspector', initial: 2.3, min: 230, node: <Inspector /> },
          ]}
        />
      </main>
      <StatusBar />
      <Notice />
      {dialogOpen && <LazyDialogs />}
      {fileOver && <div className="file-drop-overlay">Drop a .brio.json file to import it</div>}
    </div>
  );
}
