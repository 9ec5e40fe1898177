import { describe, expect, it } from 'vitest';
import type { SolverState } from '../solver/types';
import { parseEvents } from './runHeadless';
import { TrajectoryRecorder, trajectoryToCsv } from './trajectory';

const state = (joints: number[]): SolverState =>
  ({ jointValues: joints, origin: { translation: [0, 0, 0], rotation: [0, 0, 0, 1] } }) as unknown as SolverState;

describe('trajectory export', () => {
  it('writes one CSV row per frame with state, events (quoted when needed), base pose and joints', () => {
    const names: Record<string, string> = { on: 'Power On', idle: 'Idle, waiting' };
    const rec = new TrajectoryRecorder({ program: 'p', robot: 'r', seed: 1, jointNames: ['j1', 'j2'] }, (id) => names[id]);
    rec.add(0, 'on', [{ time: 0, kind: 'start', stateId: 'on' }], state([0, 0]));
    rec.add(
      0.5,
      'idle',
      [{ time: 0.5, kind: 'transition', transitionId: 't', from: 'on', to: 'idle', trigger: { type: 'timer', seconds: 0.5 } }],
      state([0.1, -0.2]),
    );
    rec.addLog([{ time: 0.6, kind: 'rejected', event: 'say "hi"', stateId: 'idle', message: 'no transition' }]);
    const csv = trajectoryToCsv(rec.result()).trim().split('\n');
    expect(csv[0]).toBe('t,state,events,base_x,base_y,base_z,base_qx,base_qy,base_qz,base_qw,j1,j2');
    expect(csv[1]).toBe('0,Power On,start at Power On,0,0,0,0,0,0,1,0,0');
    expect(csv[2]).toBe('0.5,"Idle, waiting","timer 0.5 s: Power On → Idle, waiting | rejected ""say ""hi"""": no transition",0,0,0,0,0,0,1,0.1,-0.2');
    expect(rec.result().log).toHaveLength(3);
  });

  it('stamps an event at its log time, not in the next frame, with times rounded to the microsecond', () => {
    const rec = new TrajectoryRecorder({ program: 'p', robot: 'r', seed: 1, jointNames: ['j'] }, (id) => ({ idle: 'Idle', greet: 'Greeting' })[id] ?? id);
    const dt = 1 / 60;
    let t = 0;
    rec.add(t, 'idle', [{ time: 0, kind: 'start', stateId: 'idle' }], state([0]));
    for (let k = 0; k < 60; k++) rec.add((t += dt), 'idle', [], state([0])); // t sums to 1.0000000000000007
    expect(t).not.toBe(1);
    // an event fired between frames, at the last frame's time, arrives with the next frame
    const fired = { time: t, kind: 'transition', transitionId: 'x', from: 'idle', to: 'greet', trigger: { type: 'event', label: 'hello' } } as const;
    rec.add(t + dt, 'greet', [fired], state([0.1]));
    const csv = trajectoryToCsv(rec.result()).trim().split('\n');
    expect(csv[61]).toBe('1,Idle,"""hello"": Idle → Greeting",0,0,0,0,0,0,1,0');
    expect(csv[62]).toBe('1.016667,Greeting,,0,0,0,0,0,0,1,0.1');
    expect(rec.result().log).toEqual([
      { time: 0, kind: 'start', stateId: 'idle', stateName: 'Idle' },
      { ...fired, time: 1, fromName: 'Idle', toName: 'Greeting' },
    ]);
  });

  it('reads an events file, naming the bad entry', () => {
    expect(parseEvents([{ t: 1, event: 'a' }])).toEqual([{ t: 1, event: 'a' }]);
    expect(() => parseEvents({})).toThrow('JSON list');
    expect(() => parseEvents([{ t: -1, event: 'a' }])).toThrow('event [0]: "t" must be a number of seconds ≥ 0, got -1');
    expect(() => parseEvents([{ t: 1, event: 'a' }, { t: 2 }])).toThrow('event [1]: "event" must be a non-empty label');
  });
});
