// A playback session: the runtime plus the solver it drives, stepped by the caller at a fixed rate.
// The same class runs in the browser's solver worker and in the headless runner (Node), so a run
// with the same program, events, step and seed gives the same trajectory.
// Modes: `preview` solves one chosen state (the designer's selection) without a clock;
// `playing` advances playback time (× speed) and follows the program; `paused` holds;
// `ended` is reached SETTLE_SECONDS after Power Off's blend finished (the robot has settled).
import type { CompiledProgram } from '../program/types';
import type { RobotInfo, SolveInput, Solver, SolverConfig, SolverState } from '../solver/types';
import type { Targets } from './blend';
import { PlaybackRuntime, type EventSource, type FireResult, type PlaybackLogEntry, type RuntimeSnapshot } from './runtime';
import { diffShapes } from './shapeDiff';

export type SolverFactory = (config: SolverConfig) => Solver;

export type SessionMode = 'preview' | 'playing' | 'paused' | 'ended';

/** Seconds the solver keeps running after the blend into Power Off, so the robot comes to rest. */
export const SETTLE_SECONDS = 1;

export type SessionFrame = {
  state: SolverState;
  /** Monotonic solver clock (seconds); restarts at 0 when a run starts. */
  solverTime: number;
  mode: SessionMode;
  previewStateId: string | null;
  /** Null in preview. */
  playback: RuntimeSnapshot | null;
  /** Log entries since the previous frame. */
  log: PlaybackLogEntry[];
};

export function solverConfig(urdf: string, program: CompiledProgram, initialJoints?: Record<string, number>): SolverConfig {
  return {
    urdf,
    objectives: program.objectives,
    rootBounds: program.rootBounds,
    shapes: program.shapes,
    options: { seed: program.seed },
    ...(initialJoints ? { initialJoints } : {}),
  };
}

/** What forces a new solver (anything but weights, goals and shapes). */
const structureKey = (urdf: string, p: CompiledProgram) =>
  JSON.stringify([urdf.length, p.objectives.map(({ weight: _w, goal: _g, ...rest }) => rest), p.rootBounds, p.seed]) + urdf;

export class PlaybackSession {
  private solver: Solver;
  private urdf: string;
  private program: CompiledProgram;
  private key: string;
  private pendingShapes: SolveInput['shapeUpdates'] = [];
  /** Objectives the solver holds at a nonzero weight this session put there (see `weightsToSend`). */
  private weighted = new Set<string>();
  private runtime: PlaybackRuntime | null = null;
  private reported = 0;
  /** Log entries of a run stopped by `load`, whose runtime is gone, not taken yet. */
  private stoppedLog: PlaybackLogEntry[] = [];
  private lastState: SolverState | null = null;
  private endedAt: number | null = null;
  /** The next step is a run's first frame: it is solved at time 0. */
  private fresh = false;
  mode: SessionMode = 'preview';
  previewStateId: string | null = null;
  speed = 1;
  solverTime = 0;
  /** Whether frames list the proximity pairs (the studio's proximity lines, when shown); the solver skips them otherwise. */
  proximity = false;

  constructor(
    private readonly makeSolver: SolverFactory,
    urdf: string,
    program: CompiledProgram,
  ) {
    this.urdf = urdf;
    this.program = program;
    this.key = structureKey(urdf, program);
    this.solver = makeSolver(solverConfig(urdf, program));
  }

  robot(): RobotInfo {
    return this.solver.robotInfo();
  }

  /** The names of the solver's objectives (the program's properties and the baselines). */
  objectiveNames(): string[] {
    return this.solver.objectiveNames();
  }

  /**
   * Takes an edited program. Goal, weight and shape edits reach the running solver; other edits
   * rebuild it from the current pose. A run whose active state the program no longer has (the
   * state was deleted, another program was opened) stops, with a `stopped` log entry, and the
   * session previews from the pose the robot is in. A failure (bad robot or objective) keeps the
   * old solver and program.
   */
  load(urdf: string, program: CompiledProgram): RobotInfo {
    this.stopIfActiveStateGone(program);
    const key = structureKey(urdf, program);
    if (key !== this.key) {
      // Same robot: rebuild from the current pose; another robot starts from its own.
      const next = this.makeSolver(solverConfig(urdf, program, urdf === this.urdf ? this.currentJoints() : undefined));
      try {
        this.runtime?.setProgram(program);
      } catch (e) {
        next.free();
        throw e;
      }
      this.replaceSolver(next);
    } else {
      this.runtime?.setProgram(program);
      this.pendingShapes = [...(this.pendingShapes ?? []), ...diffShapes(this.program.shapes, program.shapes)];
    }
    this.urdf = urdf;
    this.program = program;
    this.key = key;
    return this.robot();
  }

  preview(stateId: string | null) {
    if (stateId !== null && !this.program.states[stateId]) throw new Error(`cannot preview "${stateId}": the program has no such state`);
    this.previewStateId = stateId;
  }

  /** Starts a run at Power On from a fresh solver (so every run is reproducible), or resumes a paused one. */
  play() {
    if (this.mode === 'paused' && this.runtime) {
      this.mode = 'playing';
      return;
    }
    this.replaceSolver(this.makeSolver(solverConfig(this.urdf, this.program)));
    this.lastState = null;
    this.solverTime = 0;
    this.runtime = new PlaybackRuntime(this.program, 0);
    this.reported = 0;
    this.stoppedLog = [];
    this.endedAt = null;
    this.fresh = true;
    this.mode = 'playing';
  }

  pause() {
    if (this.mode === 'playing') this.mode = 'paused';
  }

  /** Ends the run; the session goes back to previewing, from the pose the robot is in. */
  stop() {
    this.runtime = null;
    this.endedAt = null;
    this.mode = 'preview';
  }

  setSpeed(speed: number) {
    if (!(Number.isFinite(speed) && speed > 0 && speed <= 10)) throw new Error(`speed must be a number in (0, 10], got ${speed}`);
    this.speed = speed;
  }

  /** An event at playback time `time` (default: now). Only while a run is going. */
  fire(label: string, time?: number, source?: EventSource): FireResult {
    if (!this.runtime) return { ok: false, message: `"${label}" was not sent: nothing is playing` };
    return this.runtime.fire(label, time, source);
  }

  playbackTime(): number | null {
    return this.runtime?.time ?? null;
  }

  /**
   * Advances by `dt` seconds of wall time (× speed while playing) and solves one frame. Returns null
   * when there is nothing to solve (paused, ended). `force` steps a paused run (the Step button).
   */
  step(dt: number, force = false): SessionFrame | null {
    if (this.mode === 'ended' || (this.mode === 'paused' && !force)) return null;
    let targets: Targets;
    if (this.runtime) {
      const playDt = this.fresh ? 0 : dt * this.speed;
      this.fresh = false;
      this.runtime.advanceTo(this.runtime.time + playDt);
      this.solverTime += playDt;
      targets = this.runtime.targets();
      this.checkSettled();
    } else {
      this.solverTime += dt;
      targets = this.previewTargets();
    }
    const shapeUpdates = this.pendingShapes;
    const input: SolveInput = { time: this.solverTime, weights: this.weightsToSend(targets.weights), goals: targets.goals };
    if (shapeUpdates?.length) input.shapeUpdates = shapeUpdates;
    if (this.proximity) input.proximity = true;
    const state = this.solver.solve(input);
    this.weighted = new Set(Object.keys(targets.weights).filter((name) => targets.weights[name] > 0));
    this.pendingShapes = [];
    this.lastState = state;
    return {
      state,
      solverTime: this.solverTime,
      mode: this.mode,
      previewStateId: this.previewStateId,
      playback: this.snapshot(),
      log: this.takeLog(),
    };
  }

  snapshot(): RuntimeSnapshot | null {
    return this.runtime?.snapshot() ?? null;
  }

  /** The run's log entries not taken before. */
  takeLog(): PlaybackLogEntry[] {
    const log = this.runtime ? this.runtime.log.slice(this.reported) : [];
    this.reported += log.length;
    if (this.stoppedLog.length === 0) return log;
    const stopped = [...this.stoppedLog, ...log];
    this.stoppedLog = [];
    return stopped;
  }

  private stopIfActiveStateGone(program: CompiledProgram) {
    const run = this.runtime;
    if (!run || program.states[run.activeStateId]) return;
    const { activeStateId: stateId, time } = run;
    const stateName = this.program.states[stateId]?.name ?? stateId;
    this.stoppedLog = [...this.takeLog(), { time, kind: 'stopped', stateId, stateName }];
    this.stop();
  }

  dispose() {
    this.solver.free();
  }

  /**
   * Targets list only the objectives in play (absent = weight 0), but the solver keeps a weight until
   * told otherwise: an objective weighted last frame and absent now is sent as 0.
   */
  private weightsToSend(weights: Record<string, number>): Record<string, number> {
    const out = { ...weights };
    for (const name of this.weighted) if (!(name in out)) out[name] = 0;
    return out;
  }

  /** A new solver holds the compiled weights: 0 for every property. */
  private replaceSolver(next: Solver) {
    this.solver.free();
    this.solver = next;
    this.weighted.clear();
    this.pendingShapes = [];
  }

  private previewTargets(): Targets {
    const id = this.previewStateId && this.program.states[this.previewStateId] ? this.previewStateId : this.program.initialStateId;
    const s = this.program.states[id];
    return { weights: s.weights, goals: s.goals };
  }

  private checkSettled() {
    const r = this.runtime!;
    if (!r.ended) return;
    const snap = r.snapshot();
    const blendEnd = snap.blend ? snap.blend.start + snap.blend.duration : r.enteredAt;
    this.endedAt ??= blendEnd + SETTLE_SECONDS;
    if (r.time >= this.endedAt) this.mode = 'ended';
  }

  private currentJoints(): Record<string, number> | undefined {
    if (!this.lastState) return undefined;
    const values = this.lastState.jointValues;
    return Object.fromEntries(this.solver.robotInfo().jointNames.map((name, i) => [name, values[i]]));
  }
}
