// The only code that posts to the solver worker. Maps request ids to promises, keeps at most one
// request of each latest-wins kind waiting (proximity checks, program loads: stale ones resolve to
// null), hands the worker loop's frames to `onFrame`, and turns a dead or crashed worker into a clear
// error, respawning it (and reloading the program) on the next request.
import type { CompiledProgram } from '../program/types';
import { ProgramPartsWriter } from './programParts';
import { LatestOnly } from './latestOnly';
import { SolverRequestError, type FromSolver, type LoopFrame, type PlaybackCommand, type SessionStatus, type SolverErrorData, type ToSolver } from './protocol';
import type { RobotInfo, SolverConfig, SolverState } from '../solver/types';
import type { FireResult } from '../playback/runtime';
import { takeSolverWorker } from './workerPool';

type Pending = { resolve: (m: FromSolver) => void; reject: (e: SolverRequestError) => void };
type DistributiveOmit<T, K extends keyof T> = T extends unknown ? Omit<T, K> : never;
export type ProgramLoaded = { robot: RobotInfo; status: SessionStatus };
export type Controlled = { status: SessionStatus; fired?: FireResult };

export class SolverClient {
  private worker: Worker | null = null;
  private nextId = 1;
  private pending = new Map<number, Pending>();
  private program: { urdf: string; program: CompiledProgram } | null = null;
  private needsReload = false;
  /** The compiled parts the current worker holds (a new worker holds none). */
  private parts = new ProgramPartsWriter();
  /** Sent with every program load (a restarted worker gets it again) and on change. */
  private proximity = false;
  private readonly proximities = new LatestOnly((config: SolverConfig) => this.runProximity(config));
  private readonly loads = new LatestOnly((p: { urdf: string; program: CompiledProgram }) => this.runLoad(p));
  private readonly makeWorker: () => Worker;
  /** Called with every worker-level failure (load error, crash), for the UI to show. */
  onWorkerError: (e: SolverErrorData) => void = () => {};
  /** Every frame the worker's fixed-rate loop solves. */
  onFrame: (frame: LoopFrame) => void = () => {};
  /** The loop stopped on a solve error (it restarts with the next load or command). */
  onLoopError: (e: SolverErrorData) => void = () => {};

  constructor(makeWorker: () => Worker = takeSolverWorker) {
    this.makeWorker = makeWorker;
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const w = this.makeWorker();
    this.parts = new ProgramPartsWriter();
    w.onmessage = (ev: MessageEvent<FromSolver>) => this.receive(ev.data);
    w.onerror = (ev) => {
      ev.preventDefault?.();
      this.lose({ kind: 'workerLost', message: `the solver worker stopped: ${ev.message || 'it failed to load'}` });
    };
    this.worker = w;
    return w;
  }

  private lose(error: SolverErrorData) {
    this.worker?.terminate();
    this.worker = null;
    this.needsReload = this.program !== null;
    for (const p of this.pending.values()) p.reject(new SolverRequestError(error));
    this.pending.clear();
    this.onWorkerError(error);
  }

  private receive(msg: FromSolver) {
    if (msg.type === 'ready') return;
    if (msg.type === 'frame') return this.onFrame(msg.frame);
    if (msg.type === 'loopFailed') {
      if (msg.error.kind === 'panic') return this.lose(msg.error);
      return this.onLoopError(msg.error);
    }
    const p = this.pending.get(msg.id);
    if (msg.type === 'failed' && msg.error.kind === 'panic') {
      this.pending.delete(msg.id);
      p?.reject(new SolverRequestError(msg.error));
      this.lose(msg.error); // a trapped wasm instance is not reused
      return;
    }
    if (msg.type === 'failed' && msg.id === -1) {
      this.lose(msg.error);
      return;
    }
    if (!p) return;
    this.pending.delete(msg.id);
    if (msg.type === 'failed') p.reject(new SolverRequestError(msg.error));
    else p.resolve(msg);
  }

  private request(msg: DistributiveOmit<ToSolver, 'id'>): Promise<FromSolver> {
    const id = this.nextId++;
    const worker = this.ensureWorker();
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      worker.postMessage({ ...msg, id } as ToSolver);
    });
  }

  private async expect<T extends FromSolver['type']>(msg: DistributiveOmit<ToSolver, 'id'>, type: T): Promise<Extract<FromSolver, { type: T }>> {
    const reply = await this.request(msg);
    if (reply.type !== type) throw new Error(`unexpected reply ${reply.type} to ${msg.type}`);
    return reply as Extract<FromSolver, { type: T }>;
  }

  /** Describes a URDF using the solver's own parser (for live validation). */
  async inspectUrdf(urdf: string): Promise<RobotInfo> {
    return (await this.expect({ type: 'inspectUrdf', urdf }, 'urdfInspected')).robot;
  }

  /**
   * The proximity report of `config`'s robot at its start pose, from a solver the worker builds for
   * this request alone. Rejects with a typed error for a bad URDF or shape; a newer call replaces a
   * waiting one (which resolves to null).
   */
  measureProximity(config: SolverConfig): Promise<SolverState['proximity'] | null> {
    return this.proximities.run(config);
  }

  private async runProximity(config: SolverConfig): Promise<SolverState['proximity']> {
    return (await this.expect({ type: 'measureProximity', config }, 'proximityMeasured')).proximity;
  }

  /**
   * Loads (or, after an edit, updates) the program the worker's loop plays; frames arrive on
   * `onFrame`. A newer call replaces a waiting one (which resolves to null).
   */
  loadProgram(urdf: string, program: CompiledProgram): Promise<ProgramLoaded | null> {
    return this.loads.run({ urdf, program });
  }

  private async runLoad(p: { urdf: string; program: CompiledProgram }): Promise<ProgramLoaded> {
    this.ensureWorker(); // a new worker (after a crash) comes with a writer holding no parts
    const program = this.parts.write(p.program);
    const msg = await this.expect({ type: 'loadProgram', urdf: p.urdf, program, proximity: this.proximity }, 'programLoaded').catch((e: unknown) => {
      this.parts = new ProgramPartsWriter(); // what the worker kept of a refused load is unknown: the next one sends every part
      throw e;
    });
    this.program = p;
    this.needsReload = false;
    return { robot: msg.robot, status: msg.status };
  }

  /**
   * Drops the program the worker plays (its loop stops) and forgets it: a worker started after a
   * crash gets no program until the next `loadProgram`. A load waiting to be sent is dropped too.
   */
  async unloadProgram(): Promise<void> {
    this.loads.drop();
    this.program = null;
    this.needsReload = false;
    if (this.worker) await this.expect({ type: 'unloadProgram' }, 'programUnloaded');
  }

  /** Play, pause, stop, step, speed, rate, preview a state, or fire a simulated event. */
  async control(command: PlaybackCommand): Promise<Controlled> {
    if (this.needsReload && this.program) await this.runLoad(this.program);
    const msg = await this.expect({ type: 'control', command }, 'controlled');
    return { status: msg.status, ...(msg.fired ? { fired: msg.fired } : {}) };
  }

  /** Whether the loop's frames list proximity pairs (only while something shows them: they cost distance queries). */
  async setProximity(on: boolean): Promise<void> {
    if (on === this.proximity) return;
    this.proximity = on;
    if (this.program && !this.needsReload) await this.control({ type: 'proximity', on });
  }

  dispose() {
    this.worker?.terminate();
    this.worker = null;
    this.proximities.drop();
    this.loads.drop();
    for (const p of this.pending.values()) p.reject(new SolverRequestError({ kind: 'workerLost', message: 'the solver was closed' }));
    this.pending.clear();
  }
}
