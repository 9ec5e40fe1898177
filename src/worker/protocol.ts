// The only language spoken between the app and the solver worker. Requests are imperative verbs,
// responses past tense; every request carries an `id` that its response echoes.
// Conventions: metres, radians, seconds; quaternions [x, y, z, w]; robot base frame, Z up;
// joint vectors in the order of `RobotInfo.jointNames`. Errors are data: { kind, message }.
import type { EventSource, FireResult, PlaybackLogEntry, RuntimeSnapshot } from '../playback/runtime';
import type { SessionMode } from '../playback/session';
import type { LinkFrame, RobotInfo, SolverConfig, SolverState } from '../solver/types';
import type { ProgramParts } from './programParts';

export const SOLVER_PROTOCOL_VERSION = 8;

/**
 * The name of the worker that only inspects URDFs (src/worker/urdfInspector.ts): it skips the solver's
 * warm-up, which only the solving worker needs (see `warmUp` in solver.worker.ts).
 */
export const INSPECTOR_WORKER_NAME = 'urdf-inspector';

/** The worker's solve loop runs at this rate unless told otherwise (solves per second). */
export const DEFAULT_SOLVE_RATE = 60;

/** Commands to the playback session hosted in the worker. */
export type PlaybackCommand =
  | { type: 'preview'; stateId: string | null }
  | { type: 'play' }
  | { type: 'pause' }
  | { type: 'stop' }
  /** One fixed step of playback while paused. */
  | { type: 'step' }
  | { type: 'speed'; speed: number }
  /** `source: 'robot'`: the event came from the robot link (logged as such). */
  | { type: 'fire'; label: string; source?: EventSource }
  | { type: 'rate'; hz: number }
  /** Whether frames list proximity pairs (the studio's proximity lines); off, the solver skips the distance queries. */
  | { type: 'proximity'; on: boolean };

/** Where the session is; sent with every frame and in reply to every command. */
export type SessionStatus = {
  mode: SessionMode;
  previewStateId: string | null;
  speed: number;
  rate: number;
  playback: RuntimeSnapshot | null;
  /** Log entries not reported before. */
  log: PlaybackLogEntry[];
};

/**
 * A solved State as the loop's frames carry it, without what the page never reads: each joint's
 * name and value again beside `jointValues`, and each link's pose in its parent's frame (some 50 of
 * a frame's 130 objects, copied and collected 60 times a second); its `costs` only of the
 * objectives in play (weight > 0), not of a program's other properties.
 */
export type FrameState = Omit<SolverState, 'joints' | 'frames'> & { frames: Pick<LinkFrame, 'link' | 'world'>[] };

/** One solved frame from the worker's fixed-rate loop. */
export type LoopFrame = {
  state: FrameState;
  solveMs: number;
  solverTime: number;
  status: SessionStatus;
  /** Set when this solve took longer than the loop's period or steps had to be skipped to keep time. */
  overrun: { budgetMs: number; solveMs: number; droppedSteps: number } | null;
};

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
  /** An input beyond one of the solver's limits (`limits()`, `src/solver/limits.ts`): URDF size or nesting, counts. */
  'tooLarge',
  /** No program has been loaded yet (or its solver could not be built). */
  'noSolver',
  /** The wasm module trapped; the worker is restarted. */
  'panic',
  /** The worker died or could not start. */
  'workerLost',
] as const;
export type SolverErrorKind = (typeof SOLVER_ERROR_KINDS)[number];
export type SolverErrorData = { kind: SolverErrorKind; message: string };

export type ToSolver =
  | { type: 'inspectUrdf'; id: number; urdf: string }
  /** Builds a solver for `config`, solves its first frame with the proximity report and frees it. */
  | { type: 'measureProximity'; id: number; config: SolverConfig }
  /** Builds the playback session (or updates it after an edit) and starts the solve loop. */
  /** `program`: the CompiledProgram in parts, each sent to the worker once (`ProgramPartsWriter`); `proximity`: as the `proximity` command, for the loaded session (default false). */
  | { type: 'loadProgram'; id: number; urdf: string; program: ProgramParts; proximity?: boolean }
  | { type: 'control'; id: number; command: PlaybackCommand }
  /** Drops the playback session and stops the loop (the page's program cannot run: its robot did not load). */
  | { type: 'unloadProgram'; id: number };

export type FromSolver =
  | { type: 'ready'; protocolVersion: number; solverVersion: string }
  | { type: 'urdfInspected'; id: number; robot: RobotInfo }
  | { type: 'proximityMeasured'; id: number; proximity: SolverState['proximity'] }
  | { type: 'failed'; id: number; error: SolverErrorData }
  | { type: 'programLoaded'; id: number; robot: RobotInfo; status: SessionStatus }
  | { type: 'controlled'; id: number; status: SessionStatus; fired?: FireResult }
  | { type: 'programUnloaded'; id: number }
  | { type: 'frame'; frame: LoopFrame }
  /** The loop stopped on an error; it restarts on the next loadProgram or command. */
  | { type: 'loopFailed'; error: SolverErrorData };

/** The kinds that mean the worker itself is gone (a crash, a trapped wasm instance), not that a request failed. */
export const isWorkerLoss = (kind: SolverErrorKind) => kind === 'workerLost' || kind === 'panic';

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
