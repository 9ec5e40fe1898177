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

export type Trajectory = {
  format: typeof TRAJECTORY_FORMAT;
  version: 1;
  program: string;
  robot: string;
  seed: number;
  jointNames: string[];
  frames: TrajectoryFrame[];
  log: PlaybackLogEntry[];
};

/** One log entry as a short phrase (state ids resolved to names by `name`). */
export function describeEntry(e: PlaybackLogEntry, name: (stateId: string) => string = (id) => id): string {
  switch (e.kind) {
    case 'start':
      return `start at ${name(e.stateId)}`;
    case 'transition':
      return `${e.trigger.type === 'event' ? `"${e.trigger.label}"` : `timer ${e.trigger.seconds} s`}: ${name(e.from)} → ${name(e.to)}`;
    case 'rejected':
      return `rejected "${e.event}": ${e.message}`;
    case 'end':
      return `run ended at ${name(e.stateId)}`;
  }
}

export class TrajectoryRecorder {
  private frames: TrajectoryFrame[] = [];
  private log: PlaybackLogEntry[] = [];

  constructor(
    private readonly meta: { program: string; robot: string; seed: number; jointNames: string[] },
    private readonly stateName: (stateId: string) => string = (id) => id,
  ) {}

  get length() {
    return this.frames.length;
  }

  add(t: number, stateId: string, log: PlaybackLogEntry[], state: SolverState) {
    this.log.push(...log);
    this.frames.push({
      t,
      state: this.stateName(stateId),
      events: log.map((e) => describeEntry(e, this.stateName)),
      base: state.origin,
      joints: [...state.jointValues],
    });
  }

  /** Log entries that arrived outside a frame (an event sent while paused) join the next frame's. */
  addLog(log: PlaybackLogEntry[]) {
    const last = this.frames.at(-1);
    this.log.push(...log);
    if (last) last.events.push(...log.map((e) => describeEntry(e, this.stateName)));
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

/** One header row, then one row per frame; several events in a frame are joined with " | ". */
export function trajectoryToCsv(t: Trajectory): string {
  const rows = [[...CSV_FIXED_COLUMNS, ...t.jointNames].map(csvCell).join(',')];
  for (const f of t.frames) {
    rows.push([f.t, f.state, f.events.join(' | '), ...f.base.translation, ...f.base.rotation, ...f.joints].map(csvCell).join(','));
  }
  return rows.join('\n') + '\n';
}

export function trajectoryToJson(t: Trajectory): string {
  return JSON.stringify(t, null, 1) + '\n';
}
