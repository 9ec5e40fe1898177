// Fast per-frame data (solved state, timing, recent history for the plots). A vanilla store read
// inside useFrame and by canvases, never bound to React state; the status bar samples it a few
// times a second.
import { createStore } from 'zustand/vanilla';
import { FrameHistory } from './frameHistory';
import type { FrameState, LoopFrame } from '../worker/protocol';
import { RateCounter } from './rateCounter';
import { WorstFrameWindow } from '../playback/worstFrame';

/** Seconds of history kept for the plots (at 60 Hz). */
export const HISTORY_SECONDS = 10;

export type LiveState = {
  /** Increments on every solved frame. */
  frame: number;
  jointNames: string[];
  jointValues: number[];
  lastState: FrameState | null;
  /** Playback time of the last frame (null when not playing). */
  playbackTime: number | null;
  /** Moving average of the worker's solve time. */
  solveMs: number;
  lastFrameAt: number;
  /** The last overrun and when (performance.now()) it was seen. */
  overrun: (NonNullable<LoopFrame['overrun']> & { at: number }) | null;
  /** Joint values over the last seconds (solver time). */
  joints: FrameHistory;
  /** The worker's solve times over the last seconds (performance.now()), for the slowest one. */
  solveTimes: WorstFrameWindow;
};

export const liveStore = createStore<LiveState>(() => ({
  frame: 0,
  jointNames: [],
  jointValues: [],
  lastState: null,
  playbackTime: null,
  solveMs: 0,
  lastFrameAt: 0,
  overrun: null,
  joints: new FrameHistory(60 * HISTORY_SECONDS),
  solveTimes: new WorstFrameWindow(),
}));

const SMOOTHING = 0.1;
const arrivals = new RateCounter();
const renders = new RateCounter();

/** The simulator drew a frame (called from its render loop; kept out of the store's state). */
export function recordRender(now: number) {
  renders.tick(now);
}

/** Frames the simulator drew in the last second. */
export const drawnPerSecond = (now: number) => renders.rate(now);

/** Solved frames received from the worker in the last second (0 once they stop). */
export const solvedPerSecond = (now: number) => arrivals.rate(now);

/** A new robot is shown: its joints (at zero, no history) until its program's frames arrive. */
export function showRobotJoints(jointNames: string[]) {
  liveStore.getState().joints.clear(jointNames.length);
  liveStore.setState({ jointNames, jointValues: jointNames.map(() => 0), lastState: null, playbackTime: null });
}

const frameListeners = new Set<(frame: LoopFrame) => void>();

/** Calls `listener` with every frame recorded from now on (the robot link publishes from here). */
export function onLoopFrame(listener: (frame: LoopFrame) => void): () => void {
  frameListeners.add(listener);
  return () => frameListeners.delete(listener);
}

/** Records one frame from the worker's loop. */
export function recordLoopFrame(frame: LoopFrame, now: number) {
  const s = liveStore.getState();
  arrivals.tick(now);
  s.joints.push(frame.solverTime, frame.state.jointValues);
  s.solveTimes.push(now, frame.solveMs);
  liveStore.setState({
    frame: s.frame + 1,
    jointValues: frame.state.jointValues,
    lastState: frame.state,
    playbackTime: frame.status.playback?.time ?? null,
    solveMs: s.frame ? s.solveMs + SMOOTHING * (frame.solveMs - s.solveMs) : frame.solveMs,
    lastFrameAt: now,
    overrun: frame.overrun ? { ...frame.overrun, at: now } : s.overrun,
  });
  for (const listener of frameListeners) listener(frame);
}

declare global {
  interface Window {
    /** For end-to-end tests and debugging: read-only access to live solver data. */
    __brio?: { live: typeof liveStore };
  }
}
if (typeof window !== 'undefined') window.__brio = { ...window.__brio, live: liveStore };
