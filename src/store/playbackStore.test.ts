import { beforeEach, describe, expect, it } from 'vitest';
import type { SessionStatus } from '../worker/protocol';
import { usePlaybackStore } from './playbackStore';

const status = (patch: Partial<SessionStatus>): SessionStatus => ({
  mode: 'playing',
  previewStateId: null,
  speed: 1,
  rate: 60,
  playback: null,
  log: [],
  ...patch,
});
const playback = (activeStateId: string, timers: { transitionId: string; firesAt: number }[] = []) => ({
  time: 1,
  activeStateId,
  enteredAt: 0.5,
  ended: false,
  blend: null,
  timers,
});

describe('playback store', () => {
  beforeEach(() => usePlaybackStore.setState({ mode: 'loading', activeStateId: null, log: [], problem: null, timers: [] }));

  it('takes the active state, timers and log from the worker, and changes only what changed', () => {
    const store = usePlaybackStore.getState();
    store.applyStatus(status({ playback: playback('idle', [{ transitionId: 't', firesAt: 2 }]), log: [{ time: 0, kind: 'start', stateId: 'on' }] }));
    const first = usePlaybackStore.getState();
    expect(first).toMatchObject({ mode: 'playing', activeStateId: 'idle', timers: [{ transitionId: 't', firesAt: 2 }] });
    store.applyStatus(status({ playback: playback('idle', [{ transitionId: 't', firesAt: 2 }]) }));
    expect(usePlaybackStore.getState()).toBe(first); // nothing new: no re-render
  });

  it('shows a rejected event as the problem and starts a fresh log with each run', () => {
    const store = usePlaybackStore.getState();
    store.applyStatus(status({ log: [{ time: 0, kind: 'start', stateId: 'on' }] }));
    store.applyStatus(status({ log: [{ time: 1, kind: 'rejected', event: 'wave', stateId: 'on', message: 'no transition "wave" leaves Power On' }] }));
    expect(usePlaybackStore.getState().problem).toEqual({ kind: 'rejected', message: 'no transition "wave" leaves Power On' });
    expect(usePlaybackStore.getState().log).toHaveLength(2);
    store.applyStatus(status({ log: [{ time: 0, kind: 'start', stateId: 'on' }] }));
    expect(usePlaybackStore.getState()).toMatchObject({ problem: null, log: [{ kind: 'start' }] });
  });

  it('clears a problem only of the kind named (a refusal once a program loads, not a stopped solver)', () => {
    const store = usePlaybackStore.getState();
    store.setProblem({ kind: 'stopped', message: 'the solver stopped: out of memory' });
    store.clearProblem('refused');
    expect(usePlaybackStore.getState().problem?.kind).toBe('stopped');
    store.setProblem({ kind: 'refused', message: 'the solver refused the program: unknown link' });
    store.clearProblem('refused');
    expect(usePlaybackStore.getState().problem).toBeNull();
  });

  it('a refused program ends the run on the page too (the solver runs none), until the next program loads', () => {
    const store = usePlaybackStore.getState();
    store.applyStatus(status({ playback: playback('idle', [{ transitionId: 't', firesAt: 2 }]) }));
    store.refuse('the solver refused the program: unknown link');
    expect(usePlaybackStore.getState()).toMatchObject({
      mode: 'refused',
      activeStateId: null,
      timers: [],
      problem: { kind: 'refused', message: 'the solver refused the program: unknown link' },
    });
    store.applyStatus(status({ mode: 'preview' }));
    store.clearProblem('refused');
    expect(usePlaybackStore.getState()).toMatchObject({ mode: 'preview', problem: null });
    store.refuse(null); // dropped because its robot did not load: the robot's banner is the message
    expect(usePlaybackStore.getState()).toMatchObject({ mode: 'refused', problem: null });
  });

  it('a lost worker ends the run on the page: previewing, no active state, the loss as the problem until a run starts', () => {
    const store = usePlaybackStore.getState();
    store.applyStatus(status({ playback: playback('idle', [{ transitionId: 't', firesAt: 2 }]) }));
    store.lose('the run ended: the solver worker stopped: out of memory; a new solver took over');
    expect(usePlaybackStore.getState()).toMatchObject({ mode: 'preview', activeStateId: null, timers: [], problem: { kind: 'stopped' } });
    store.applyStatus(status({ playback: playback('on'), log: [{ time: 0, kind: 'start', stateId: 'on' }] }));
    expect(usePlaybackStore.getState()).toMatchObject({ mode: 'playing', activeStateId: 'on', problem: null });
  });
});
