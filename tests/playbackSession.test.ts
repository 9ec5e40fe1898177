// The playback session driving the real wasm solver on the real Panda: timers, blends, live edits.
import { beforeAll, describe, expect, it } from 'vitest';
import { PlaybackSession, type SessionFrame, type SolverFactory } from '../src/playback/session';
import type { Vec3 } from '../src/solver/types';
import { pandaKeyframes } from './fixtures/compiledPrograms';
import { loadWasm, readRobotFile } from './helpers/wasm';

let factory: SolverFactory;
const urdf = () => readRobotFile('panda/urdf/panda.urdf');
const DT = 1 / 60;
const hand = (f: { state: { frames: { link: string; world: { translation: Vec3 } }[] } }) =>
  f.state.frames.find((x) => x.link === 'panda_hand')!.world.translation;
const dist = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

beforeAll(async () => {
  const api = await loadWasm();
  factory = (config) => new api.Solver(config);
});

describe('playback session with the real solver', () => {
  it('plays the keyframes: the hand reaches A, then B, and the run ends after Power Off settles', () => {
    const s = new PlaybackSession(factory, urdf(), pandaKeyframes());
    s.play();
    const frames: SessionFrame[] = [];
    for (let i = 0; i < 60 * 5; i++) {
      const f = s.step(DT);
      if (!f) break;
      frames.push(f);
    }
    const at = (t: number) => frames.find((f) => f.playback!.time >= t - 1e-9)!;
    expect(at(1.1).playback!.activeStateId).toBe('a');
    expect(dist(hand(at(1.1)), [0.45, 0.15, 0.45])).toBeLessThan(0.01);
    expect(at(2.1).playback!.activeStateId).toBe('b');
    expect(dist(hand(at(2.15)), [0.45, -0.15, 0.55])).toBeLessThan(0.01);
    const log = frames.flatMap((f) => f.log).map((e) => `${e.kind}@${e.time.toFixed(3)}`);
    expect(log).toEqual(['start@0.000', 'transition@0.200', 'transition@1.200', 'transition@2.200', 'end@2.200']);
    // Power Off at 2.2 s, its blend 0.5 s, then one second to settle.
    expect(frames.at(-1)!.mode).toBe('ended');
    expect(frames.at(-1)!.playback!.time).toBeCloseTo(3.7, 1);
    expect(s.step(DT)).toBeNull();
    s.dispose();
  });

  it('previews a chosen state without a clock, and a goal edit reaches the running solver', () => {
    const program = pandaKeyframes();
    const s = new PlaybackSession(factory, urdf(), program);
    s.preview('a');
    let f = s.step(DT)!;
    for (let i = 0; i < 90; i++) f = s.step(DT)!;
    expect(f.mode).toBe('preview');
    expect(f.playback).toBeNull();
    expect(dist(hand(f), [0.45, 0.15, 0.45])).toBeLessThan(0.01);
    const edited = structuredClone(program);
    edited.states.a.goals.grip = { type: 'Translation', value: [0.4, 0.2, 0.35] };
    s.load(urdf(), edited);
    for (let i = 0; i < 90; i++) f = s.step(DT)!;
    expect(dist(hand(f), [0.4, 0.2, 0.35])).toBeLessThan(0.01);
    expect(() => s.preview('nope')).toThrow('no such state');
    s.dispose();
  });

  it('a new objective rebuilds the solver from the current pose', () => {
    const program = pandaKeyframes();
    const s = new PlaybackSession(factory, urdf(), program);
    s.preview('a');
    let f = s.step(DT)!;
    for (let i = 0; i < 60; i++) f = s.step(DT)!;
    const before = hand(f);
    const edited = structuredClone(program);
    edited.objectives.push({ name: 'wrist', kind: 'PositionMatch', link: 'panda_link7', weight: 0, goal: { type: 'Translation', value: [0.3, 0, 0.5] } });
    for (const st of Object.values(edited.states)) st.weights.wrist = 0;
    s.load(urdf(), edited);
    expect(s.objectiveNames()).toContain('wrist');
    f = s.step(DT)!;
    expect(dist(hand(f), before)).toBeLessThan(0.01); // no jump back to the home pose
    s.dispose();
  });

  it('states list only their own weights: an objective of the state left is sent as 0 once, then not at all', () => {
    const sparse = pandaKeyframes();
    sparse.objectives.push({ name: 'elbow', kind: 'JointMatch', joint: 'panda_joint4', weight: 0, goal: { type: 'Scalar', value: -2 } });
    sparse.states.on.weights = { limits: 10, smooth: 5 };
    sparse.states.a.weights = { grip: 50, limits: 10, smooth: 5 };
    sparse.states.b.weights = { elbow: 40, limits: 10, smooth: 5 };
    sparse.states.b.goals = {};
    sparse.states.off.weights = { limits: 10, smooth: 5 };
    const sent: Record<string, number>[] = [];
    const recording: SolverFactory = (config) => {
      const solver = factory(config);
      const solve = solver.solve.bind(solver);
      solver.solve = (input) => (sent.push({ ...input.weights }), solve(input));
      return solver;
    };
    const s = new PlaybackSession(recording, urdf(), sparse);
    s.play();
    const frames: SessionFrame[] = [];
    for (let i = 0; i < 150; i++) frames.push(s.step(DT)!);
    const zeroed = sent.findIndex((w) => w.grip === 0); // the frame the blend into b completes
    expect(zeroed).toBeGreaterThan(0);
    expect(sent[zeroed - 1].grip).toBeGreaterThan(0);
    expect(sent[zeroed]).toEqual({ elbow: 40, limits: 10, smooth: 5, grip: 0 });
    const inB = sent.filter((_, i) => i > zeroed && frames[i].playback!.activeStateId === 'b');
    expect(inB.length).toBeGreaterThan(20);
    for (const w of inB) expect(w).toEqual({ elbow: 40, limits: 10, smooth: 5 });
    const elbow = frames[zeroed + 25].state.jointValues[3];
    expect(elbow).toBeCloseTo(-2, 1); // with a's hand target gone, the elbow reaches its goal
    s.dispose();
  });

  it('a run whose active state is deleted stops, says so in its log, and holds the pose; a new run starts clean', () => {
    const program = pandaKeyframes();
    const s = new PlaybackSession(factory, urdf(), program);
    s.play();
    let f = s.step(DT)!;
    while (f.playback!.time < 1) f = s.step(DT)!; // in a, 0.8 s in
    expect(f.playback!.activeStateId).toBe('a');
    const pose = hand(f);
    const withoutA = structuredClone(program);
    delete withoutA.states.a;
    withoutA.transitions = [{ id: 'on-b', from: 'on', to: 'b', trigger: { type: 'timer', seconds: 0.2 }, blend: 0.3 }, program.transitions[2]];
    withoutA.objectives.push({ name: 'wrist', kind: 'PositionMatch', link: 'panda_link7', weight: 0, goal: { type: 'Translation', value: [0.3, 0, 0.5] } });
    for (const st of Object.values(withoutA.states)) st.weights.wrist = 0; // and a new solver, as a structural edit brings
    s.load(urdf(), withoutA);
    expect(s.mode).toBe('preview');
    f = s.step(DT)!;
    expect(f.mode).toBe('preview');
    expect(f.playback).toBeNull();
    expect(f.log).toEqual([{ time: expect.closeTo(1, 1), kind: 'stopped', stateId: 'a', stateName: 'A' }]);
    expect(dist(hand(f), pose)).toBeLessThan(0.02); // no jump: the new solver starts from the pose the run left
    expect(s.step(DT)!.log).toEqual([]);
    s.play();
    expect(s.step(DT)!.log.map((e) => e.kind)).toEqual(['start']);
    s.dispose();
  });

  it('a load that fails keeps the run and the solver it had, and frees the solver it built', () => {
    let live = 0;
    const counting: SolverFactory = (config) => {
      const solver = factory(config);
      live++;
      const free = solver.free.bind(solver);
      solver.free = () => (live--, free());
      return solver;
    };
    const program = pandaKeyframes();
    const s = new PlaybackSession(counting, urdf(), program);
    s.play();
    s.step(DT);
    const dangling = structuredClone(program);
    dangling.transitions.push({ id: 'x', from: 'a', to: 'nowhere', trigger: { type: 'timer', seconds: 1 }, blend: 0 });
    dangling.objectives.push({ name: 'wrist', kind: 'PositionMatch', link: 'panda_link7', weight: 0, goal: { type: 'Translation', value: [0.3, 0, 0.5] } });
    expect(() => s.load(urdf(), dangling)).toThrow('names the state "nowhere"');
    expect(live).toBe(1);
    expect(s.step(DT)!.mode).toBe('playing');
    s.dispose();
    expect(live).toBe(0);
  });

  it('pause holds, step advances one frame, stop returns to preview', () => {
    const s = new PlaybackSession(factory, urdf(), pandaKeyframes());
    s.play();
    s.step(DT);
    s.pause();
    expect(s.step(DT)).toBeNull();
    const stepped = s.step(DT, true)!;
    expect(stepped.playback!.time).toBeCloseTo(DT, 12); // a run's first frame is solved at 0
    s.setSpeed(2);
    s.play();
    expect(s.step(DT)!.playback!.time).toBeCloseTo(3 * DT, 12);
    expect(() => s.setSpeed(0)).toThrow('speed must be');
    s.stop();
    expect(s.step(DT)!.mode).toBe('preview');
    expect(s.fire('x')).toEqual({ ok: false, message: '"x" was not sent: nothing is playing' });
    s.dispose();
  });
});
