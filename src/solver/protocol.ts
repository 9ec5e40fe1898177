// The only language spoken between the app and the solver worker. Requests are imperative verbs,
// responses past tense; every request carries an `id` that its response echoes.
// Conventions: metres, radians, seconds; quaternions [x, y, z, w]; robot base frame, Z up;
// joint vectors in the order of `RobotInfo.jointNames`. Errors are data: { kind, message }.
import type { RobotInfo, SolveInput, SolverConfig, SolverState } from './types';

export const SOLVER_PROTOCOL_VERSION = 1;

/** Mirrors `SolverError::kind` in Rust, plus the failures only the JS side can see. */
export const SOLVER_ERROR_KINDS = [
  'invalidUrdf',
  'unsupportedJoint',
  'emptyRobot',
  'unknownLink',
  'unknownJoint',
  'unknownObjective',
  'duplicateObjective',
  'wrongGoalType',
  'invalidNumber',
  'invalidInput',
  /** No solver has been created yet (or its creation failed). */
  'noSolver',
  /** The wasm module trapped; the worker is restarted. */
  'panic',
  /** The worker died or could not start. */
  'workerLost',
] as const;
export type SolverErrorKind = (typeof SOLVER_ERROR_KINDS)[number];
export type SolverErrorData = { kind: SolverErrorKind; message: string };

export type ToSolver =
  | { type: 'createSolver'; id: number; config: SolverConfig }
  | { type: 'solve'; id: number; input: SolveInput }
  | { type: 'inspectUrdf'; id: number; urdf: string };

export type FromSolver =
  | { type: 'ready'; protocolVersion: number; solverVersion: string }
  | { type: 'solverCreated'; id: number; robot: RobotInfo; objectiveNames: string[] }
  | { type: 'solved'; id: number; state: SolverState; solveMs: number }
  | { type: 'urdfInspected'; id: number; robot: RobotInfo }
  | { type: 'failed'; id: number; error: SolverErrorData };

export function isSolverErrorKind(kind: unknown): kind is SolverErrorKind {
  return typeof kind === 'string' && (SOLVER_ERROR_KINDS as readonly string[]).includes(kind);
}

/** Turns anything thrown by the wasm module into error data. A `WebAssembly.RuntimeError` is a panic. */
export function toSolverError(e: unknown): SolverErrorData {
  if (typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError) {
    return { kind: 'panic', message: `the solver crashed: ${e.message}` };
  }
  if (e instanceof Error) {
    return { kind: isSolverErrorKind(e.name) ? e.name : 'invalidInput', message: e.message };
  }
  return { kind: 'invalidInput', message: String(e) };
}

export class SolverRequestError extends Error {
  readonly kind: SolverErrorKind;
  constructor(data: SolverErrorData) {
    super(data.message);
    this.name = 'SolverRequestError';
    this.kind = data.kind;
  }
}

export function assertNever(x: never): never {
  throw new Error(`unexpected message: ${JSON.stringify(x)}`);
}
