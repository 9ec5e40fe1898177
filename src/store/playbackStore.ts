// Where playback is, for React: the mode, the active state, its timers and events, the run's log,
// the last problem. Updated from the worker's frames only when something changes (the fast
// playback clock is in liveStore). Commands go through the controller the solve loop installs.
import { useEffect, useState } from 'react';
import { create } from 'zustand';
import type { PlaybackLogEntry, RuntimeSnapshot } from '../playback/runtime';
import type { SessionMode } from '../playback/session';
import type { PlaybackCommand, SessionStatus } from '../worker/protocol';
import { liveStore } from './liveStore';

export type PlaybackController = (command: PlaybackCommand) => void;

/** Where a problem came from: the solver stopped, a program that cannot be compiled for the robot or
 * that the solver refused, a command that failed, an event no transition takes. */
export type ProblemKind = 'stopped' | 'unplayable' | 'refused' | 'command' | 'rejected';
export type PlaybackProblem = { kind: ProblemKind; message: string };

export type PlaybackStore = {
  /**
   * 'loading' until the first program reached the solver; 'refused' while the solver holds none
   * (it refused the last one it was sent, or dropped it because the program's robot did not load:
   * nothing plays until a program loads).
   */
  mode: SessionMode | 'loading' | 'refused';
  speed: number;
  rate: number;
  /** The state the run is in (null when not playing: the simulator previews the selection). */
  activeStateId: string | null;
  enteredAt: number;
  timers: RuntimeSnapshot['timers'];
  blend: RuntimeSnapshot['blend'];
  log: PlaybackLogEntry[];
  /** The last thing that went wrong, in words. */
  problem: PlaybackProblem | null;
  controller: PlaybackController | null;
  send: (command: PlaybackCommand) => void;
  applyStatus: (status: SessionStatus) => void;
  setProblem: (problem: PlaybackProblem | null) => void;
  /**
   * The solver refused the program (`message` says why) or was told to drop it (null: the robot's
   * error banner says why), and runs none: no run, no active state.
   */
  refuse: (message: string | null) => void;
  /** The solver's worker died (`message` says so): no run, no active state; a command starts a new one. */
  lose: (message: string) => void;
  /** Clears the problem if it is of this kind (a refusal, once a program loads). */
  clearProblem: (kind: ProblemKind) => void;
  setController: (controller: PlaybackController | null) => void;
};

const sameTimers = (a: RuntimeSnapshot['timers'], b: RuntimeSnapshot['timers']) =>
  a.length === b.length && a.every((t, i) => t.transitionId === b[i].transitionId && t.firesAt === b[i].firesAt);

export const usePlaybackStore = create<PlaybackStore>()((set, get) => ({
  mode: 'loading',
  speed: 1,
  rate: 60,
  activeStateId: null,
  enteredAt: 0,
  timers: [],
  blend: null,
  log: [],
  problem: null,
  controller: null,
  send: (command) => get().controller?.(command),
  applyStatus: (status) => {
    const s = get();
    const p = status.playback;
    const patch: Partial<PlaybackStore> = {};
    if (s.mode !== status.mode) patch.mode = status.mode;
    if (s.speed !== status.speed) patch.speed = status.speed;
    if (s.rate !== status.rate) patch.rate = status.rate;
    const active = p?.activeStateId ?? null;
    if (s.activeStateId !== active) patch.activeStateId = active;
    if (p && s.enteredAt !== p.enteredAt) patch.enteredAt = p.enteredAt;
    const timers = p?.timers ?? [];
    if (!sameTimers(s.timers, timers)) patch.timers = timers;
    const blendKey = (b: RuntimeSnapshot['blend']) => (b ? `${b.toStateId}@${b.start}` : '');
    if (blendKey(s.blend) !== blendKey(p?.blend ?? null)) patch.blend = p?.blend ?? null;
    if (status.log.length) {
      const fresh = status.log.some((e) => e.kind === 'start');
      patch.log = fresh ? [...status.log] : [...s.log, ...status.log];
      const rejected = status.log.filter((e) => e.kind === 'rejected').at(-1);
      if (rejected && rejected.kind === 'rejected') patch.problem = { kind: 'rejected', message: rejected.message };
      else if (fresh) patch.problem = null;
    }
    if (Object.keys(patch).length) set(patch);
  },
  setProblem: (problem) => set({ problem }),
  refuse: (message) => set({ mode: 'refused', activeStateId: null, timers: [], blend: null, problem: message === null ? null : { kind: 'refused', message } }),
  lose: (message) => set({ mode: 'preview', activeStateId: null, timers: [], blend: null, problem: { kind: 'stopped', message } }),
  clearProblem: (kind) => get().problem?.kind === kind && set({ problem: null }),
  setController: (controller) => set({ controller }),
}));

export const selectIsRunning = (s: PlaybackStore) => s.mode === 'playing' || s.mode === 'paused';
/** Whether there is a run to stop: playing, paused, or ended and holding its last pose. */
export const selectHasRun = (s: PlaybackStore) => selectIsRunning(s) || s.mode === 'ended';
/** Whether Play and Step can be sent: the solver holds a program (not still loading, none refused or dropped). */
export const selectCanPlay = (s: PlaybackStore) => s.mode !== 'loading' && s.mode !== 'refused';

/** Seconds left on a timed transition of the active state (null if it is not counting), ~10 updates a second. */
export function useTimerRemaining(transitionId: string): number | null {
  const timer = usePlaybackStore((s) => s.timers.find((t) => t.transitionId === transitionId) ?? null);
  const running = usePlaybackStore(selectIsRunning);
  const [now, setNow] = useState(() => liveStore.getState().playbackTime);
  useEffect(() => {
    if (!timer || !running) return;
    const id = setInterval(() => setNow(liveStore.getState().playbackTime), 100);
    return () => clearInterval(id);
  }, [timer, running]);
  if (!timer || !running || now === null) return null;
  return Math.max(0, timer.firesAt - now);
}
