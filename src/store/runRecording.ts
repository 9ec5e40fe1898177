// The studio's recording of the current (or last) run, for trajectory export. A run starts with
// its 'start' log entry (which may come in the reply to Play, before any frame); log entries that
// arrive outside a frame join the next frame's events.
import type { CompiledProgram } from '../program/types';
import type { LoopFrame } from '../worker/protocol';
import type { PlaybackLogEntry } from '../playback/runtime';
import { TrajectoryRecorder, type Trajectory } from '../playback/trajectory';
import { create } from 'zustand';

/** How many frames the recording holds, for the export buttons (a store of its own: it changes every frame of a run). */
export const useRecordedFrames = create<{ frames: number }>()(() => ({ frames: 0 }));

let recorder: TrajectoryRecorder | null = null;
let pending: PlaybackLogEntry[] = [];

export type RecordingContext = { programName: string; robotName: string; jointNames: string[]; program: CompiledProgram };

function startIfNew(log: PlaybackLogEntry[], ctx: RecordingContext) {
  if (recorder && !log.some((e) => e.kind === 'start')) return;
  recorder = new TrajectoryRecorder(
    { program: ctx.programName, robot: ctx.robotName, seed: ctx.program.seed, jointNames: ctx.jointNames },
    (id) => ctx.program.states[id]?.name ?? id,
  );
  pending = [];
}

/** Records a loop frame if it belongs to a run. */
export function recordRunFrame(frame: LoopFrame, ctx: RecordingContext): void {
  const p = frame.status.playback;
  if (!p) return;
  startIfNew(frame.status.log, ctx);
  recorder!.add(p.time, p.activeStateId, [...pending, ...frame.status.log], frame.state);
  pending = [];
  if (useRecordedFrames.getState().frames !== recorder!.length) useRecordedFrames.setState({ frames: recorder!.length });
}

/** Log entries reported outside a frame (the reply to Play, an event fired while paused). */
export function recordRunLog(log: PlaybackLogEntry[], ctx: RecordingContext) {
  if (!log.length) return;
  if (log.some((e) => e.kind === 'start')) startIfNew(log, ctx);
  pending.push(...log);
}

export function currentTrajectory(): Trajectory | null {
  if (!recorder || !recorder.length) return null;
  if (pending.length) {
    recorder.addLog(pending);
    pending = [];
  }
  return recorder.result();
}
