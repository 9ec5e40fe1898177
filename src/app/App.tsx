import { StateCanvas } from '../editor/StateCanvas';
import { Simulator } from '../sim/Simulator';
import { ErrorBanner } from './ErrorBanner';
import { StatusBar } from './StatusBar';
import { useSolverLoop } from './useSolverLoop';
import { RobotButton } from '../robots/ui/RobotButton';
import { RobotOverlay } from '../robots/ui/RobotOverlay';

export function App() {
  useSolverLoop();
  return (
    <div className="app">
      <header className="top-bar">
        <span className="brand" aria-label="Brio">Brio</span>
        <span className="program-name">Reach demo</span>
        <RobotButton />
      </header>
      <main className="workspace">
        <div className="sim-pane">
          <Simulator />
          <RobotOverlay />
          <ErrorBanner />
        </div>
        <StateCanvas />
      </main>
      <StatusBar />
    </div>
  );
}
