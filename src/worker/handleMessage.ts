// The worker's logic as a pure function of (message, wasm API), so tests can drive it in Node with
// the real wasm build and no Worker.
import type { LoopClock } from './fixedRateLoop';
import { assertNever, SOLVER_PROTOCOL_VERSION, toSolverError, type FromSolver, type ToSolver } from './protocol';
import { createSessionHost, type SessionHostOptions } from './sessionHost';
import type { WasmApi, WasmSolver } from '../solver/wasmApi';

export type Post = (msg: FromSolver) => void;

/**
 * Creates the message handler. It owns at most one one-shot solver (`createSolver` / `solve`, the
 * Develop-level API; a new `createSolver` replaces it) and the playback session with its
 * fixed-rate loop (`loadProgram` / `control`, see sessionHost.ts).
 */
export function createHandler(api: WasmApi, now: () => number = () => performance.now(), clock?: LoopClock, options: SessionHostOptions = {}) {
  let solver: WasmSolver | null = null;
  const host = createSessionHost(api, clock, options);

  const handle = (msg: ToSolver, post: Post): void => {
    try {
      switch (msg.type) {
        case 'loadProgram':
        case 'control':
          host.handle(msg, post);
          return;
        case 'createSolver': {
          const next = new api.Solver(msg.config);
          solver?.free();
          solver = next;
          post({ type: 'solverCreated', id: msg.id, robot: next.robotInfo(), objectiveNames: next.objectiveNames() });
          return;
        }
        case 'solve': {
          if (!solver) {
            post({ type: 'failed', id: msg.id, error: { kind: 'noSolver', message: 'no solver: create one first' } });
            return;
          }
          const t0 = now();
          const state = solver.solve(msg.input);
          post({ type: 'solved', id: msg.id, state, solveMs: now() - t0 });
          return;
        }
        case 'inspectUrdf':
          post({ type: 'urdfInspected', id: msg.id, robot: api.inspectUrdf(msg.urdf) });
          return;
        default:
          assertNever(msg);
      }
    } catch (e) {
      post({ type: 'failed', id: msg.id, error: toSolverError(e) });
    }
  };

  return { handle, dispose: host.dispose, ready: (): FromSolver => ({ type: 'ready', protocolVersion: SOLVER_PROTOCOL_VERSION, solverVersion: api.version() }) };
}
