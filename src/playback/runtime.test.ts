import { describe, expect, it } from 'vitest';
import { greeterProgram } from '../../tests/fixtures/compiledPrograms';
import { PlaybackError, PlaybackRuntime } from './runtime';

const kinds = (r: PlaybackRuntime) => r.log.map((e) => (e.kind === 'transition' ? `${e.time}:${e.from}>${e.to}` : `${e.time}:${e.kind}`));

describe('playback runtime', () => {
  it('starts at Power On and takes a timed transition at its exact due time, whatever the frame step', () => {
    const r = new PlaybackRuntime(greeterProgram());
    expect(r.activeStateId).toBe('on');
    r.advanceTo(0.4);
    expect(r.activeStateId).toBe('on');
    const entries = r.advanceTo(0.7);
    expect(r.activeStateId).toBe('idle');
    expect(entries).toEqual([expect.objectContaining({ kind: 'transition', time: 0.5, from: 'on', to: 'idle' })]);
    expect(r.enteredAt).toBe(0.5);
  });

  it('an event before the timer wins', () => {
    const r = new PlaybackRuntime(greeterProgram());
    r.advanceTo(1);
    expect(r.fire('person approaches', 3)).toMatchObject({ ok: true, transition: { id: 'idle-greet' } });
    expect(r.activeStateId).toBe('greet');
    r.advanceTo(4.9);
    expect(r.activeStateId).toBe('greet'); // greet's own 2 s timer counts from 3 s
    r.advanceTo(5);
    expect(r.activeStateId).toBe('idle');
  });

  it('a timer due before an event wins, and the late event is reported against the new state', () => {
    const r = new PlaybackRuntime(greeterProgram());
    r.advanceTo(0.2); // still in Power On; the event arrives after its 0.5 s timer was due
    const result = r.fire('person approaches', 0.6);
    expect(result.ok).toBe(true); // the timer fired at 0.5, Idle listens for the event
    expect(kinds(r)).toEqual(['0:start', '0.5:on>idle', '0.6:idle>greet']);
    r.fire('person approaches', 1);
    expect(r.log.at(-1)).toMatchObject({ kind: 'rejected', event: 'person approaches', stateId: 'greet' });
  });

  it('at an exact tie the timer wins', () => {
    const r = new PlaybackRuntime(greeterProgram());
    r.advanceTo(0.5);
    r.fire('person approaches', 10.5); // Idle's 10 s timer to Power Off is due at exactly 10.5
    expect(r.activeStateId).toBe('off');
    expect(r.log.at(-1)).toMatchObject({ kind: 'rejected', message: expect.stringContaining('after the run ended') });
  });

  it('reports an event that names no outgoing transition, listing what the state listens for', () => {
    const r = new PlaybackRuntime(greeterProgram());
    r.advanceTo(1);
    const result = r.fire('wave');
    expect(result).toEqual({ ok: false, message: 'no transition "wave" leaves Idle (it listens for "person approaches")' });
    expect(r.activeStateId).toBe('idle');
    expect(r.log.at(-1)).toMatchObject({ kind: 'rejected', event: 'wave', time: 1, stateId: 'idle' });
    expect(new PlaybackRuntime(greeterProgram()).fire('wave')).toMatchObject({ ok: false, message: expect.stringContaining('listens for no events') });
  });

  it('chains several timers inside one large step and ends at Power Off', () => {
    const r = new PlaybackRuntime(greeterProgram());
    r.advanceTo(100);
    expect(kinds(r)).toEqual(['0:start', '0.5:on>idle', '10.5:idle>off', '10.5:end']);
    expect(r.ended).toBe(true);
    expect(r.timers()).toEqual([]);
    expect(r.events()).toEqual([]);
  });

  it('blends weights and goals over the blend duration, starting from a mid-blend snapshot', () => {
    const r = new PlaybackRuntime(greeterProgram());
    r.advanceTo(0.5);
    expect(r.targets().weights.reach).toBe(0); // the blend into Idle has just started
    r.advanceTo(0.75);
    expect(r.targets().weights.reach).toBeCloseTo(25, 10); // halfway (smoothstep(0.5) = 0.5)
    r.fire('person approaches'); // interrupts the Idle blend at 25
    expect(r.targets().weights.reach).toBeCloseTo(25, 10);
    r.advanceTo(1.75);
    expect(r.targets()).toEqual({ weights: { reach: 50, look: 30, limits: 10 }, goals: greeterProgram().states.greet.goals });
    expect(r.snapshot().blend).toBeNull();
  });

  it('shows the countdown of each timer of the active state', () => {
    const r = new PlaybackRuntime(greeterProgram());
    r.advanceTo(0.1);
    expect(r.snapshot()).toMatchObject({ activeStateId: 'on', timers: [{ transitionId: 'on-idle', firesAt: 0.5 }] });
  });

  it('refuses time going backwards and programs it cannot run, with the culprit named', () => {
    const r = new PlaybackRuntime(greeterProgram());
    r.advanceTo(2);
    expect(() => r.advanceTo(1)).toThrow('cannot go back');
    const bad = greeterProgram();
    bad.transitions[0].trigger = { type: 'timer', seconds: 0 };
    expect(() => new PlaybackRuntime(bad)).toThrow(/transition "on-idle" has a timer of 0 s/);
    const missing = greeterProgram();
    missing.transitions[1].to = 'nowhere';
    expect(() => new PlaybackRuntime(missing)).toThrow(PlaybackError);
    const edited = greeterProgram();
    delete (edited.states as Record<string, unknown>).on;
    edited.initialStateId = 'idle';
    edited.transitions = edited.transitions.filter((t) => t.from !== 'on');
    expect(() => r.setProgram(edited)).not.toThrow(); // the active state (idle) survives the edit
    const r2 = new PlaybackRuntime(greeterProgram());
    expect(() => r2.setProgram(edited)).toThrow('the active state "on" was removed');
  });
});
