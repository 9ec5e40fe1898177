// Hosts the playback session inside the worker: builds it from `loadProgram`, runs the fixed-rate
// solve loop, applies commands at once (the loop always solves the latest state of things; nothing
// queues) and posts one `frame` per solve.
import { PlaybackSession } from '../playback/session';
import type { CompiledProgram } from '../program/types';
import { FixedRateLoop, realClock, type LoopClock } from './fixedRateLoop';
import { ProgramPartsReader } from './programParts';
import type { Solver, SolverConfig, SolverState, WasmApi } from '../solver/types';
import { DEFAULT_SOLVE_RATE, toSolverError, type FrameState, type FromSolver, type PlaybackCommand, type SessionStatus, type ToSolver } from './protocol';

type Post = (msg: FromSolver) => void;

function parseProgramJson(text: string): CompiledProgram {
  try {
    return JSON.parse(text) as CompiledProgram;
  } catch (e) {
    throw new Error(`the compiled program is not JSON: ${(e as Error).message}`, { cause: e });
  }
}

export type SessionHostOptions = {
  /**
   * Each solve overwrites the previous frame's State in place (`solveInto`: no garbage per frame).
   * Only where every posted frame is copied at once (the worker's `postMessage`), never when a
   * caller keeps the frames it is given.
   */
  reuseState?: boolean;
};

/** What a frame carries of a solved State (`FrameState`). */
export function frameState({ joints: _joints, frames, costs, ...rest }: SolverState): FrameState {
  return { ...rest, frames: frames.map((f) => ({ link: f.link, world: f.world })), costs: costs.filter((c) => c.weight > 0) };
}

/** `s`, its `solve` turned into one that writes into the State of the solve before. */
export function reusingSolver(s: Solver): Solver {
  let last: SolverState | null = null;
  s.solve = (input) => (last = s.solveInto(input, last));
  return s;
}

export function createSessionHost(api: WasmApi, clock: LoopClock = realClock, options: SessionHostOptions = {}) {
  const makeSolver = (config: SolverConfig): Solver => (options.reuseState ? reusingSolver(new api.Solver(config)) : new api.Solver(config));
  let session: PlaybackSession | null = null;
  let post: Post = () => {};
  const parts = new ProgramPartsReader();
  const loop = new FixedRateLoop((dt, dropped) => tick(dt, dropped), DEFAULT_SOLVE_RATE, clock);

  const status = (s: PlaybackSession): SessionStatus => ({
    mode: s.mode,
    previewStateId: s.previewStateId,
    speed: s.speed,
    rate: loop.rate,
    playback: s.snapshot(),
    log: s.takeLog(),
  });

  function tick(dt: number, dropped: number, force = false) {
    if (!session) return;
    const t0 = clock.now();
    let frame;
    try {
      frame = session.step(dt, force);
    } catch (e) {
      loop.stop();
      post({ type: 'loopFailed', error: toSolverError(e) });
      return;
    }
    if (!frame) return;
    const solveMs = clock.now() - t0;
    const budgetMs = loop.periodMs;
    post({
      type: 'frame',
      frame: {
        state: frameState(frame.state),
        solveMs,
        solverTime: frame.solverTime,
        status: { mode: frame.mode, previewStateId: frame.previewStateId, speed: session.speed, rate: loop.rate, playback: frame.playback, log: frame.log },
        overrun: solveMs > budgetMs || dropped > 0 ? { budgetMs, solveMs, droppedSteps: dropped } : null,
      },
    });
  }

  function command(s: PlaybackSession, c: PlaybackCommand) {
    switch (c.type) {
      case 'preview':
        return s.preview(c.stateId);
      case 'play':
        return s.play();
      case 'pause':
        return s.pause();
      case 'stop':
        return s.stop();
      case 'speed':
        return s.setSpeed(c.speed);
      case 'rate':
        return loop.setRate(c.hz);
      case 'proximity':
        s.proximity = c.on;
        return;
      case 'step':
        if (s.mode === 'preview') s.play(); // Step from a stop starts a run at Power On, paused
        s.pause();
        return tick(1 / loop.rate, 0, true);
      case 'fire':
        return s.fire(c.label, undefined, c.source);
    }
  }

  /** Handles the session's messages; returns false for messages that are not its own. */
  function handle(msg: ToSolver, postTo: Post): boolean {
    post = postTo;
    if (msg.type === 'loadProgram') {
      let robot;
      try {
        const program = parseProgramJson(parts.read(msg.program));
        robot = session ? session.load(msg.urdf, program) : (session = new PlaybackSession(makeSolver, msg.urdf, program)).robot();
      } catch (e) {
        // The open program is the refused one: stop solving the one before it (the caller reports why).
        dispose();
        throw e;
      }
      session!.proximity = msg.proximity ?? false;
      loop.start();
      post({ type: 'programLoaded', id: msg.id, robot, status: status(session) });
      return true;
    }
    if (msg.type === 'unloadProgram') {
      dispose();
      post({ type: 'programUnloaded', id: msg.id });
      return true;
    }
    if (msg.type === 'control') {
      if (!session) {
        post({ type: 'failed', id: msg.id, error: { kind: 'noSolver', message: 'no program loaded: load one before playing it' } });
        return true;
      }
      const result = command(session, msg.command);
      if (!loop.running) loop.start();
      const fired = msg.command.type === 'fire' ? (result as ReturnType<PlaybackSession['fire']>) : undefined;
      post({ type: 'controlled', id: msg.id, status: status(session), ...(fired ? { fired } : {}) });
      return true;
    }
    return false;
  }

  const dispose = () => {
    loop.stop();
    session?.dispose();
    session = null;
  };
  return { handle, dispose };
}
