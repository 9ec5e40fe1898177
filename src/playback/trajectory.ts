// What the robot did during a run, frame by frame: playback time, active state, what happened in
// that frame (transitions, rejected events), base pose and joint values. Exported as JSON or CSV.
import type { SolverState, Transform } from '../solver/types';
import type { PlaybackLogEntry } from './runtime';

export const TRAJECTORY_FORMAT = 'brio.trajectory';

export type TrajectoryFrame = {
  /** Playback time, seconds. */
  t: number;
  state: string;
  /** What happened since the previous frame, in words (see `describeEntry`). */
  events: string[];
  base: Transform;
  /** In `jointNames` order. */
  joints: number[];
};

/** A log entry with the names of the states it names (the ids stay, for tools). */
export type TrajectoryLogEntry = PlaybackLogEntry & { stateName?: string; fromName?: string; toName?: string };

export type Trajectory = {
  format: typeof TRAJECTORY_FORMAT;
  version: 1;
  program: string;
  robot: string;
  seed: number;
  jointNames: string[];
  frames: TrajectoryFrame[];
  log: TrajectoryLogEntry[];
};

const fromRobot = (e: { source?: string }) => (e.source === 'robot' ? ' from the robot' : '');

/** One log entry as a short phrase (state ids resolved to names by `name`). */
export function describeEntry(e: PlaybackLogEntry, name: (stateId: string) => string = (id) => id): string {
  switch (e.kind) {
    case 'start':
      return `start at ${name(e.stateId)}`;
    case 'transition':
      return `${e.trigger.type === 'event' ? `"${e.trigger.label}"${fromRobot(e)}` : `timer ${e.trigger.seconds} s`}: ${name(e.from)} → ${name(e.to)}`;
    case 'rejected':
      return `rejected "${e.event}"${fromRobot(e)}: ${e.message}`;
    case 'end':
      return `run ended at ${name(e.stateId)}`;
    case 'stopped':
      return `run stopped: its state ${e.stateName} is no longer in the program`;
  }
}

/** Times as recorded: to the microsecond (a fixed-rate clock adds up to 1.0000000000000013). */
export const roundTime = (t: number) => Math.round(t * 1e6) / 1e6;

function named(e: PlaybackLogEntry, name: (stateId: string) => string): TrajectoryLogEntry {
  const time = roundTime(e.time);
  return e.kind === 'transition'
    ? { ...e, time, fromName: name(e.from), toName: name(e.to) }
    : { ...e, time, stateName: e.kind === 'stopped' ? e.stateName : name(e.stateId) };
}

/**
 * Records a run frame by frame. Each log entry is listed in the last frame at or before its time
 * (an event fired between frames is stamped at the frame it happened after, not the next one), or
 * in the frame being added when it happened after the last one.
 */
export class TrajectoryRecorder {
  private frames: TrajectoryFrame[] = [];
  private log: TrajectoryLogEntry[] = [];
  /** How many frames and log entries `takeFinal` has handed out. */
  private taken = { frames: 0, log: 0 };

  constructor(
    readonly meta: { program: string; robot: string; seed: number; jointNames: string[] },
    private readonly stateName: (stateId: string) => string = (id) => id,
  ) {}

  get length() {
    return this.frames.length;
  }

  add(t: number, stateId: string, log: PlaybackLogEntry[], state: Pick<SolverState, 'origin' | 'jointValues'>) {
    const time = roundTime(t);
    const last = this.frames.at(-1);
    const earlier = last ? log.filter((e) => roundTime(e.time) <= last.t) : [];
    this.addLog(earlier);
    const now = log.filter((e) => !earlier.includes(e));
    this.log.push(...now.map((e) => named(e, this.stateName)));
    this.frames.push({
      t: time,
      state: this.stateName(stateId),
      events: now.map((e) => describeEntry(e, this.stateName)),
      base: state.origin,
      joints: [...state.jointValues],
    });
  }

  /** Log entries that arrived outside a frame (an event sent while paused) join the last frame's. */
  addLog(log: PlaybackLogEntry[]) {
    const last = this.frames.at(-1);
    this.log.push(...log.map((e) => named(e, this.stateName)));
    if (last) last.events.push(...log.map((e) => describeEntry(e, this.stateName)));
  }

  /**
   * The frames (and their log entries, in log order) that no later frame can change, since the
   * previous call: all but the newest frame, whose events may still grow, or all with `all` (the
   * run is over). For streaming a run as it goes.
   */
  takeFinal(all = false): { frames: TrajectoryFrame[]; log: TrajectoryLogEntry[] } {
    const end = all ? this.frames.length : Math.max(this.taken.frames, this.frames.length - 1);
    const frames = this.frames.slice(this.taken.frames, end);
    // The log is the frames' events in frame order (after any entries from before the first
    // frame): the entries of the frames still open are its tail.
    const logEnd = this.log.length - this.frames.slice(end).reduce((n, f) => n + f.events.length, 0);
    const log = this.log.slice(this.taken.log, logEnd);
    this.taken = { frames: end, log: logEnd };
    return { frames, log };
  }

  result(): Trajectory {
    return { format: TRAJECTORY_FORMAT, version: 1, ...this.meta, frames: this.frames, log: this.log };
  }
}

const csvCell = (v: string | number) => {
  const s = String(v);
  return /[",\n]/.test(s) ? `"${s.replaceAll('"', '""')}"` : s;
};

export const CSV_FIXED_COLUMNS = ['t', 'state', 'events', 'base_x', 'base_y', 'base_z', 'base_qx', 'base_qy', 'base_qz', 'base_qw'];

/** The CSV header line (no line end). */
export const csvHeader = (jointNames: string[]) => [...CSV_FIXED_COLUMNS, ...jointNames].map(csvCell).join(',');

/** One frame's CSV line (no line end); several events in a frame are joined with " | ". */
export const csvRow = (f: TrajectoryFrame) =>
  [f.t, f.state, f.events.join(' | '), ...f.base.translation, ...f.base.rotation, ...f.joints].map(csvCell).join(',');

/** One header row, then one row per frame. */
export function trajectoryToCsv(t: Trajectory): string {
  return [csvHeader(t.jointNames), ...t.frames.map(csvRow)].join('\n') + '\n';
}

export function trajectoryToJson(t: Trajectory): string {
  return JSON.stringify(t, null, 1) + '\n';
}
