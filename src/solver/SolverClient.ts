// The only code that posts to the solver worker. Maps request ids to promises, keeps at most one
// solve in flight (newer solves replace a waiting one: latest wins, stale frames are dropped), and
// turns a dead or crashed worker into a clear error, respawning it on the next request.
import { SolverRequestError, type FromSolver, type SolverErrorData, type ToSolver } from './protocol';
import type { RobotInfo, SolveInput, SolverConfig, SolverState } from './types';

type Pending = { resolve: (m: FromSolver) => void; reject: (e: SolverRequestError) => void };
type DistributiveOmit<T, K extends keyof T> = T extends unknown ? Omit<T, K> : never;
export type Solved = { state: SolverState; solveMs: number };

const defaultWorker = () => new Worker(new URL('./solver.worker.ts', import.meta.url), { type: 'module' });

export class SolverClient {
  private worker: Worker | null = null;
  private nextId = 1;
  private pending = new Map<number, Pending>();
  private config: SolverConfig | null = null;
  private needsRecreate = false;
  private solveInFlight = false;
  private waitingSolve: { input: SolveInput; resolve: (r: Solved | null) => void; reject: (e: unknown) => void } | null = null;
  private readonly makeWorker: () => Worker;
  /** Called with every worker-level failure (load error, crash), for the UI to show. */
  onWorkerError: (e: SolverErrorData) => void = () => {};

  constructor(makeWorker: () => Worker = defaultWorker) {
    this.makeWorker = makeWorker;
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const w = this.makeWorker();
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
    this.needsRecreate = this.config !== null;
    for (const p of this.pending.values()) p.reject(new SolverRequestError(error));
    this.pending.clear();
    this.onWorkerError(error);
  }

  private receive(msg: FromSolver) {
    if (msg.type === 'ready') return;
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

  /** Builds (or replaces) the solver. Rejects with a typed error for a bad URDF or objective. */
  async createSolver(config: SolverConfig): Promise<{ robot: RobotInfo; objectiveNames: string[] }> {
    const msg = await this.request({ type: 'createSolver', config });
    if (msg.type !== 'solverCreated') throw new Error(`unexpected reply ${msg.type}`);
    this.config = config;
    this.needsRecreate = false;
    return { robot: msg.robot, objectiveNames: msg.objectiveNames };
  }

  /** Describes a URDF using the solver's own parser (for live validation). */
  async inspectUrdf(urdf: string): Promise<RobotInfo> {
    const msg = await this.request({ type: 'inspectUrdf', urdf });
    if (msg.type !== 'urdfInspected') throw new Error(`unexpected reply ${msg.type}`);
    return msg.robot;
  }

  /**
   * Solves one frame. If a solve is already running, this one waits; a newer call replaces it and
   * the replaced call resolves to `null` (dropped as stale).
   */
  solve(input: SolveInput): Promise<Solved | null> {
    if (this.solveInFlight) {
      this.waitingSolve?.resolve(null);
      return new Promise((resolve, reject) => {
        this.waitingSolve = { input, resolve, reject };
      });
    }
    return this.runSolve(input);
  }

  private async runSolve(input: SolveInput): Promise<Solved | null> {
    this.solveInFlight = true;
    try {
      if (this.needsRecreate && this.config) await this.createSolver(this.config);
      const msg = await this.request({ type: 'solve', input });
      if (msg.type !== 'solved') throw new Error(`unexpected reply ${msg.type}`);
      return { state: msg.state, solveMs: msg.solveMs };
    } finally {
      this.solveInFlight = false;
      const next = this.waitingSolve;
      this.waitingSolve = null;
      if (next) this.runSolve(next.input).then(next.resolve, next.reject);
    }
  }

  dispose() {
    this.worker?.terminate();
    this.worker = null;
    this.waitingSolve?.resolve(null);
    this.waitingSolve = null;
    for (const p of this.pending.values()) p.reject(new SolverRequestError({ kind: 'workerLost', message: 'the solver was closed' }));
    this.pending.clear();
  }
}
