import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './app/App';
import { prewarmSolverWorkers } from './worker/workerPool';
import './styles.css';

prewarmSolverWorkers(); // the URDF inspector's and the solve loop's: wasm loads while the app starts

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
