// Headless playback: the same session and solver as the studio, stepped at a fixed rate with
// events from a list, recording the trajectory. Deterministic: same inputs and seed, same output.
import type { CompiledProgram } from '../program/types';
import { WORST_FRAME_WINDOW_MS, WorstFrameWindow } from './worstFrame';
import { PlaybackSession, type SessionFrame, type SolverFactory } from './session';
import { TrajectoryRecorder, type Trajectory } from './trajectory';

export type ScheduledEvent = { t: number; event: string };

/** A short excerpt of a bad value for a one-line message. */
const excerpt = (v: unknown) => (JSON.stringify(v) ?? String(v)).slice(0, 40);

/** Checks an events file's content: a list of `{ "t": seconds ≥ 0, "event": label }`; errors name the first bad entry and field. */
export function parseEvents(raw: unknown): ScheduledEvent[] {
  if (!Array.isArray(raw)) throw new Error('it must hold a JSON list of { "t": seconds, "event": label }');
  return raw.map((e, i) => {
    const where = `event [${i}]`;
    if (typeof e !== 'object' || e === null) throw new Error(`${where} must be an object { "t": seconds, "event": label }`);
    const { t, event } = e as Record<string, unknown>;
    if (typeof t !== 'number' || !Number.isFinite(t) || t < 0) throw new Error(`${where}: "t" must be a number of seconds ≥ 0, got ${excerpt(t)}`);
    if (typeof event !== 'string' || !event) throw new Error(`${where}: "event" must be a non-empty label, got ${excerpt(event)}`);
    return { t, event };
  });
}

/** The slowest solve of one span of playback time (seconds), reported as the run goes. */
export type WorstFrameReport = { from: number; to: number; worstMs: number; at: number };

export type HeadlessRun = {
  makeSolver: SolverFactory;
  urdf: string;
  program: CompiledProgram;
  programName: string;
  robotName: string;
  events: ScheduledEvent[];
  /** Seconds of playback; the run also stops once Power Off has settled. */
  duration: number;
  /** Solves per second (60 by default). */
  rate?: number;
  /** Called every 5 s of playback (and at the end) with that span's slowest solve (wall time). */
  onWorstFrame?: (report: WorstFrameReport) => void;
  /** The clock solves are timed with (ms; `performance.now` by default). */
  now?: () => number;
  /** Events that arrived while the run goes (a robot link's): taken before each frame, fired at its time. */
  takeLiveEvents?: () => string[];
  /** Sees every solved frame (a robot link publishes it). */
  onFrame?: (frame: SessionFrame) => void;
};

/** Plays the run to its end and returns the whole trajectory. */
export function runHeadless(run: HeadlessRun): Trajectory {
  const steps = headlessSteps(run);
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
  }
}

/**
 * The run frame by frame: yields its recorder before the first frame and after each one (`takeFinal` gives what can be
 * written out), returns the whole trajectory. Stopping early (`return()`) frees the solver.
 */
export function* headlessSteps(run: HeadlessRun): Generator<TrajectoryRecorder, Trajectory> {
  if (!(Number.isFinite(run.duration) && run.duration > 0)) throw new Error(`the duration must be a number of seconds > 0, got ${run.duration}`);
  const rate = run.rate ?? 60;
  const session = new PlaybackSession(run.makeSolver, run.urdf, run.program);
  try {
    const robot = session.robot();
    const names = (id: string) => run.program.states[id]?.name ?? id;
    const recorder = new TrajectoryRecorder({ program: run.programName, robot: run.robotName, seed: run.program.seed, jointNames: robot.jointNames }, names);
    const events = [...run.events].sort((a, b) => a.t - b.t); // stable: same-time events keep file order
    session.play();
    yield recorder;
    const clock = run.now ?? (() => performance.now());
    // Spans [from, to) of playback time; each report covers the frames since the previous one.
    const worst = new WorstFrameWindow();
    let spanStart = 0;
    let lastTime: number | null = null;
    const report = (to: number) => {
      const w = lastTime === null ? null : worst.worst(lastTime * 1000);
      if (w && run.onWorstFrame) run.onWorstFrame({ from: spanStart, to, worstMs: w.ms, at: w.at / 1000 });
      worst.clear();
      spanStart = to;
    };
    let next = 0;
    const frames = Math.floor(run.duration * rate + 1e-9);
    for (let k = 0; k <= frames; k++) {
      const t = k / rate;
      const now = session.playbackTime()!;
      while (next < events.length && events[next].t <= t) {
        session.fire(events[next].event, Math.max(events[next].t, now));
        next++;
      }
      for (const label of run.takeLiveEvents?.() ?? []) session.fire(label, now, 'robot');
      const t0 = clock();
      const frame = session.step(t - session.playbackTime()!);
      if (!frame) break;
      const solveMs = clock() - t0;
      const time = frame.playback!.time;
      if ((time - spanStart) * 1000 >= WORST_FRAME_WINDOW_MS - 1e-6) report(time);
      worst.push(time * 1000, solveMs);
      lastTime = time;
      run.onFrame?.(frame);
      recorder.add(frame.playback!.time, frame.playback!.activeStateId, frame.log, frame.state);
      if (frame.mode === 'ended') break;
      yield recorder;
    }
    if (lastTime !== null) report(lastTime);
    return recorder.result();
  } finally {
    session.dispose();
  }
}
