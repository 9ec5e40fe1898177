// Fast per-frame data (solved joint values, the current goal marker, timing). A vanilla store read
// inside useFrame, never bound to React state; the status bar samples it a few times a second.
import { createStore } from 'zustand/vanilla';
import type { SolverState, Vec3 } from '../solver/types';

export type LiveState = {
  /** Increments on every solved frame. */
  frame: number;
  jointNames: string[];
  jointValues: number[];
  lastState: SolverState | null;
  /** Where the active Position Match goal is (for the target marker). */
  target: Vec3 | null;
  /** Exponential moving averages. */
  solveMs: number;
  framesPerSecond: number;
  lastFrameAt: number;
};

export const liveStore = createStore<LiveState>(() => ({
  frame: 0,
  jointNames: [],
  jointValues: [],
  lastState: null,
  target: null,
  solveMs: 0,
  framesPerSecond: 0,
  lastFrameAt: 0,
}));

const SMOOTHING = 0.1;

/** Records one solved frame. */
export function recordSolvedFrame(state: SolverState, solveMs: number, target: Vec3 | null, now: number) {
  const s = liveStore.getState();
  const dt = s.lastFrameAt ? (now - s.lastFrameAt) / 1000 : 0;
  const fps = dt > 0 ? 1 / dt : 0;
  liveStore.setState({
    frame: s.frame + 1,
    jointValues: state.jointValues,
    lastState: state,
    target,
    solveMs: s.frame ? s.solveMs + SMOOTHING * (solveMs - s.solveMs) : solveMs,
    framesPerSecond: s.framesPerSecond ? s.framesPerSecond + SMOOTHING * (fps - s.framesPerSecond) : fps,
    lastFrameAt: now,
  });
}

declare global {
  interface Window {
    /** For end-to-end tests and debugging: read-only access to live solver data. */
    __brio?: { live: typeof liveStore };
  }
}
if (typeof window !== 'undefined') window.__brio = { live: liveStore };
