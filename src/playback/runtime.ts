// The playback runtime: which state is active at a given playback time, driven by timers and
// simulated events. Pure and deterministic: time only moves when the caller says so.
// Rules: a state's timers start when it is entered; the shortest expired timer fires at its exact
// due time (ties: the transition listed first). An event fired at time t first lets every timer due
// at or before t fire ("first one wins"; at an exact tie the timer wins), then takes the active
// state's event transition with that label — or is reported as rejected, never silently ignored.
// Entering a Power Off state ends the run: no more transitions, the blend into it still plays out.
import type { CompiledProgram, CompiledState, Transition, Trigger } from '../program/types';
import { blendProgress, mixTargets, sharedPairs, stateTargets, type Blend, type Targets } from './blend';

export type PlaybackLogEntry =
  | { time: number; kind: 'start'; stateId: string }
  | { time: number; kind: 'transition'; transitionId: string; from: string; to: string; trigger: Trigger; source?: EventSource }
  | { time: number; kind: 'rejected'; event: string; stateId: string; message: string; source?: EventSource }
  | { time: number; kind: 'end'; stateId: string }
  /** The run stopped because an edit or a newly opened program has no state of the active state's id (see `PlaybackSession.load`). */
  | { time: number; kind: 'stopped'; stateId: string; stateName: string };

/** Where an event came from when not from the designer's buttons (absent: a button or an events file). */
export type EventSource = 'robot';

export type FireResult = { ok: true; transition: Transition } | { ok: false; message: string };

export type RuntimeSnapshot = {
  time: number;
  activeStateId: string;
  enteredAt: number;
  ended: boolean;
  blend: { fromStateId: string; toStateId: string; start: number; duration: number; progress: number } | null;
  /** The active state's timed transitions and the playback time each would fire. */
  timers: { transitionId: string; firesAt: number }[];
};

export class PlaybackError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'PlaybackError';
  }
}

/** Transitions fired by one `advanceTo` beyond which the program is taken to be looping on timers. */
const MAX_TRANSITIONS_PER_ADVANCE = 10_000;

/** Checks what the runtime relies on; throws a PlaybackError naming the culprit. */
export function checkProgram(program: CompiledProgram): void {
  if (!program.states[program.initialStateId]) throw new PlaybackError(`the initial state "${program.initialStateId}" does not exist`);
  for (const t of program.transitions) {
    for (const end of [t.from, t.to]) {
      if (!program.states[end]) throw new PlaybackError(`transition "${t.id}" names the state "${end}", which does not exist`);
    }
    if (!(Number.isFinite(t.blend) && t.blend >= 0)) throw new PlaybackError(`transition "${t.id}" has blend ${t.blend}: it must be a number of seconds ≥ 0`);
    if (t.trigger.type === 'timer' && !(Number.isFinite(t.trigger.seconds) && t.trigger.seconds > 0)) {
      throw new PlaybackError(`transition "${t.id}" has a timer of ${t.trigger.seconds} s: it must be a number of seconds > 0`);
    }
  }
}

export class PlaybackRuntime {
  private program: CompiledProgram;
  private identities = new Map<string, string>();
  time: number;
  activeStateId: string;
  enteredAt: number;
  ended = false;
  private blend: (Blend & { fromStateId: string }) | null = null;
  readonly log: PlaybackLogEntry[] = [];

  constructor(program: CompiledProgram, startTime = 0) {
    checkProgram(program);
    this.program = program;
    this.indexIdentities();
    this.time = startTime;
    this.activeStateId = program.initialStateId;
    this.enteredAt = startTime;
    this.log.push({ time: startTime, kind: 'start', stateId: this.activeStateId });
    if (this.activeState().kind === 'powerOff') this.end(startTime);
  }

  activeState(): CompiledState {
    return this.program.states[this.activeStateId];
  }

  /** Replaces the program (a live edit), keeping the active state and its clock. */
  setProgram(program: CompiledProgram): void {
    checkProgram(program);
    if (!program.states[this.activeStateId]) throw new PlaybackError(`the active state "${this.activeStateId}" was removed from the program`);
    this.program = program;
    this.indexIdentities();
  }

  /** What an objective does, without its name, weight or goal: equal identities are "the same property". */
  private indexIdentities() {
    this.identities = new Map(this.program.objectives.map(({ name, weight: _w, goal: _g, ...rest }) => [name, JSON.stringify(rest)]));
  }

  /** The active state's timed transitions, soonest first (ties in program order). */
  timers(): RuntimeSnapshot['timers'] {
    if (this.ended) return [];
    return this.program.transitions
      .filter((t) => t.from === this.activeStateId && t.trigger.type === 'timer')
      .map((t) => ({ transitionId: t.id, firesAt: this.enteredAt + (t.trigger as { seconds: number }).seconds }))
      .sort((a, b) => a.firesAt - b.firesAt);
  }

  /** The labels of the active state's event transitions, in program order. */
  events(): string[] {
    if (this.ended) return [];
    return this.program.transitions
      .filter((t) => t.from === this.activeStateId && t.trigger.type === 'event')
      .map((t) => (t.trigger as { label: string }).label);
  }

  /** Moves playback time forward, firing every timer that falls due on the way. Returns the new log entries. */
  advanceTo(time: number): PlaybackLogEntry[] {
    if (!Number.isFinite(time)) throw new PlaybackError(`playback time must be a finite number, got ${time}`);
    if (time < this.time) throw new PlaybackError(`playback time cannot go back (from ${this.time} s to ${time} s)`);
    const first = this.log.length;
    for (let fired = 0; !this.ended; fired++) {
      const due = this.timers()[0];
      if (!due || due.firesAt > time) break;
      if (fired >= MAX_TRANSITIONS_PER_ADVANCE) {
        throw new PlaybackError(
          `more than ${MAX_TRANSITIONS_PER_ADVANCE} timed transitions fired at once around state "${this.activeStateId}": the timers loop`,
        );
      }
      this.enter(
        this.program.transitions.find((t) => t.id === due.transitionId)!,
        due.firesAt,
      );
    }
    this.time = time;
    if (this.blend && blendProgress(this.blend, time) >= 1) this.blend = null;
    return this.log.slice(first);
  }

  /** An event at `time` (default: now). Timers due first win; an unknown event is logged as rejected. */
  fire(label: string, time: number = this.time, source?: EventSource): FireResult {
    this.advanceTo(time);
    const from = source ? { source } : {};
    const reject = (message: string): FireResult => {
      this.log.push({ time: this.time, kind: 'rejected', event: label, stateId: this.activeStateId, message, ...from });
      return { ok: false, message };
    };
    const state = this.activeState();
    if (this.ended) return reject(`"${label}" came after the run ended at ${state.name}`);
    const transition = this.program.transitions.find((t) => t.from === this.activeStateId && t.trigger.type === 'event' && t.trigger.label === label);
    if (!transition) {
      const offered = this.events();
      return reject(
        `no transition "${label}" leaves ${state.name}` +
          (offered.length ? ` (it listens for ${offered.map((e) => `"${e}"`).join(', ')})` : ' (it listens for no events)'),
      );
    }
    this.enter(transition, this.time, source);
    return { ok: true, transition };
  }

  /** Weights and goals for the solver at the current time, mid-blend if one is running. */
  targets(): Targets {
    return this.targetsAt(this.time);
  }

  snapshot(): RuntimeSnapshot {
    const b = this.blend;
    return {
      time: this.time,
      activeStateId: this.activeStateId,
      enteredAt: this.enteredAt,
      ended: this.ended,
      blend: b ? { fromStateId: b.fromStateId, toStateId: b.toStateId, start: b.start, duration: b.duration, progress: blendProgress(b, this.time) } : null,
      timers: this.timers(),
    };
  }

  private targetsAt(time: number): Targets {
    const to = stateTargets(this.activeState());
    return this.blend ? mixTargets(this.blend.from, to, blendProgress(this.blend, time), this.blend.pairs) : to;
  }

  private enter(transition: Transition, at: number, source?: EventSource) {
    const from = this.targetsAt(at);
    const pairs = sharedPairs(from, stateTargets(this.program.states[transition.to]), (n) => this.identities.get(n));
    this.blend = { from, pairs, fromStateId: this.activeStateId, toStateId: transition.to, start: at, duration: transition.blend };
    this.log.push({
      time: at,
      kind: 'transition',
      transitionId: transition.id,
      from: transition.from,
      to: transition.to,
      trigger: transition.trigger,
      ...(source ? { source } : {}),
    });
    this.activeStateId = transition.to;
    this.enteredAt = at;
    if (this.activeState().kind === 'powerOff') this.end(at);
  }

  private end(at: number) {
    this.ended = true;
    this.log.push({ time: at, kind: 'end', stateId: this.activeStateId });
  }
}
