// The headless runner: same program + events + seed → identical trajectories, with the real solver.
import { beforeAll, describe, expect, it } from 'vitest';
import { runHeadless, type HeadlessRun } from '../src/playback/runHeadless';
import type { SolverFactory } from '../src/playback/session';
import { HELP, main, parseArgs } from '../scripts/play/main';
import { greeterProgram, pandaKeyframes } from './fixtures/compiledPrograms';
import { loadWasm, readRobotFile } from './helpers/wasm';

let makeSolver: SolverFactory;
beforeAll(async () => {
  const api = await loadWasm();
  makeSolver = (config) => new api.Solver(config);
});
const base = (): Omit<HeadlessRun, 'program' | 'events' | 'duration'> => ({
  makeSolver,
  urdf: readRobotFile('panda/urdf/panda.urdf'),
  programName: 'test',
  robotName: 'Franka Panda',
});

describe('headless playback', () => {
  it('is identical run to run and stops once Power Off has settled', () => {
    const run = () => runHeadless({ ...base(), program: pandaKeyframes(), events: [], duration: 10 });
    const a = run();
    const b = run();
    expect(a).toEqual(b);
    expect(a.frames.at(-1)!.state).toBe('Power Off');
    expect(a.frames.at(-1)!.t).toBeCloseTo(3.7, 1); // 2.2 s Power Off + 0.5 s blend + 1 s settle, well before 10 s
    expect(a.frames[0]).toMatchObject({ t: 0, state: 'Power On', events: ['start at Power On'] });
  });

  it('fires scheduled events at their times and reports the ones no transition takes', () => {
    const t = runHeadless({
      ...base(),
      program: greeterProgram(),
      events: [
        { t: 0.2, event: 'person approaches' },
        { t: 1, event: 'person approaches' },
        { t: 1.5, event: 'wave' },
      ],
      duration: 2,
    });
    const described = t.frames.flatMap((f) => f.events.map((e) => `${f.t.toFixed(3)} ${e}`));
    expect(described).toEqual([
      '0.000 start at Power On',
      '0.200 rejected "person approaches": no transition "person approaches" leaves Power On (it listens for no events)',
      '0.500 timer 0.5 s: Power On → Idle',
      '1.000 "person approaches": Idle → Greet',
      '1.500 rejected "wave": no transition "wave" leaves Greet (it listens for no events)',
    ]);
    expect(t.frames).toHaveLength(121);
    expect(t.frames.at(-1)!.state).toBe('Greet');
  });

  it('reports the slowest solve of every 5 s of playback, where it happened', () => {
    // A clock read before and after each solve: frames 100, 400 and 650 take 3, 2 and 1 ms, the rest 0.1 ms.
    let reads = 0;
    let ms = 0;
    const now = () => {
      if (++reads % 2 === 0) ms += { 100: 3, 400: 2, 650: 1 }[reads / 2 - 1] ?? 0.1;
      return ms;
    };
    const reports: unknown[] = [];
    const t = runHeadless({ ...base(), program: greeterProgram(), events: [], duration: 12, now, onWorstFrame: (r) => reports.push(r) });
    const close = (v: number) => expect.closeTo(v, 6);
    expect(reports).toEqual([
      { from: 0, to: close(5), worstMs: close(3), at: close(100 / 60) },
      { from: close(5), to: close(10), worstMs: close(2), at: close(400 / 60) },
      { from: close(10), to: t.frames.at(-1)!.t, worstMs: close(1), at: close(650 / 60) },
    ]);
  });

  it('checks its command line', () => {
    expect(parseArgs(['p.brio.json', '--duration', '3', '--out', 'x.csv'])).toEqual({
      program: 'p.brio.json',
      events: null,
      duration: 3,
      out: 'x.csv',
      rate: 60,
    });
    expect(() => parseArgs(['p.brio.json'])).toThrow('--duration is required');
    expect(() => parseArgs(['p.brio.json', '--duration', 'soon'])).toThrow('--duration must be a number above 0 and at most 3600, got "soon"');
    expect(() => parseArgs(['p.brio.json', '--duration', '1e9'])).toThrow('--duration must be a number above 0 and at most 3600');
    expect(() => parseArgs(['p.brio.json', '--duration', '1', '--rate', '1e7'])).toThrow('--rate must be a number above 0 and at most 1000');
    expect(() => parseArgs(['p.brio.json', '--duration', '1', '--out', 'x.txt'])).toThrow('must end in .csv, .jsonl or .json');
    expect(() => parseArgs(['--duration', '1'])).toThrow('no program file');
  });

  it('prints what it takes with --help or -h and exits 0, whatever else is given', async () => {
    const lines: string[] = [];
    const original = console.log;
    console.log = (line: string) => lines.push(line);
    try {
      expect(await main(['--help'])).toBe(0);
      expect(await main(['p.brio.json', '-h', '--bogus'])).toBe(0);
    } finally {
      console.log = original;
    }
    expect(lines).toEqual([HELP, HELP]);
    for (const option of ['--events', '--duration', '--out', '--rate', '--realtime', '--link', 'Exit codes']) expect(HELP).toContain(option);
  });

  it('exits 2 with one line naming a missing or folder program file, 1 for an invalid program', async () => {
    const lines: string[] = [];
    const original = console.error;
    console.error = (line: string) => lines.push(line);
    try {
      expect(await main(['no-such.brio.json', '--duration', '1'])).toBe(2);
      expect(await main(['tests', '--duration', '1'])).toBe(2);
      expect(await main(['package.json', '--duration', '1'])).toBe(1);
    } finally {
      console.error = original;
    }
    expect(lines[0]).toBe('play: cannot read the program file no-such.brio.json: no such file');
    expect(lines[1]).toBe('play: cannot read the program file tests: it is a folder');
    expect(lines[2]).toMatch(/^play: package.json is not a valid program:/);
  });
});
