// The worker's logic as a pure function of (message, wasm API), so tests can drive it in Node with
// the real wasm build and no Worker.
import type { LoopClock } from './fixedRateLoop';
import { assertNever, SOLVER_PROTOCOL_VERSION, toSolverError, type FromSolver, type ToSolver } from './protocol';
import { createSessionHost, type SessionHostOptions } from './sessionHost';
import type { SolverConfig, SolverState, WasmApi } from '../solver/types';

export type Post = (msg: FromSolver) => void;

/** The proximity report of `config`'s robot at its start pose, from a solver built for it alone. */
function measureProximity(api: WasmApi, config: SolverConfig): SolverState['proximity'] {
  const solver = new api.Solver(config);
  try {
    return solver.solve({ time: 0, proximity: true }).proximity;
  } finally {
    solver.free();
  }
}

/**
 * Creates the message handler: the playback session with its fixed-rate loop (`loadProgram` /
 * `control`, see sessionHost.ts) and the stateless requests (`inspectUrdf`, `measureProximity`).
 */
export function createHandler(api: WasmApi, clock?: LoopClock, options: SessionHostOptions = {}) {
  const host = createSessionHost(api, clock, options);

  const handle = (msg: ToSolver, post: Post): void => {
    try {
      switch (msg.type) {
        case 'loadProgram':
        case 'control':
        case 'unloadProgram':
          host.handle(msg, post);
          return;
        case 'measureProximity':
          post({ type: 'proximityMeasured', id: msg.id, proximity: measureProximity(api, msg.config) });
          return;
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

  return {
    handle,
    dispose: host.dispose,
    ready: (): FromSolver => ({ type: 'ready', protocolVersion: SOLVER_PROTOCOL_VERSION, solverVersion: api.version() }),
  };
}
