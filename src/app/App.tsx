import { StateCanvas } from '../editor/StateCanvas';
import { Simulator } from '../sim/Simulator';
import { ErrorBanner } from './ErrorBanner';
import { StatusBar } from './StatusBar';
import { useSolverLoop } from './useSolverLoop';

export function App() {
  useSolverLoop();
  return (
    <div className="app">
      <header className="top-bar">
        <span className="brand" aria-label="Brio">Brio</span>
        <span className="program-name">Reach demo</span>
      </header>
      <main className="workspace">
        <div className="sim-pane">
          <Simulator />
          <ErrorBanner />
        </div>
        <StateCanvas />
      </main>
      <StatusBar />
    </div>
  );
}
