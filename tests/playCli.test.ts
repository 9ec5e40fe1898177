// `npm run play` through the real CLI (`node scripts/play.mjs`): streamed .csv/.jsonl output with the
// values of a whole run, a killed run leaving complete rows, and the exit codes (0, 1, 2).
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { playFile } from '../scripts/play/main';
import { trajectoryToCsv, trajectoryToJson } from '../src/playback/trajectory';

const KIOSK = 'public/examples/kiosk.brio.json';
const KIOSK_EVENTS = 'tests/fixtures/kiosk.events.json';
let dir: string;
beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'brio-play-'));
});

type Exit = { code: number | null; stdout: string; stderr: string };

function play(args: string[]) {
  const child = spawn(process.execPath, ['scripts/play.mjs', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stdout = '';
  let stderr = '';
  child.stdout.on('data', (d) => (stdout += d));
  child.stderr.on('data', (d) => (stderr += d));
  const exit = new Promise<Exit>((done) => child.on('close', (code) => done({ code, stdout, stderr })));
  return { child, exit };
}
const run = (...args: string[]) => play(args).exit;

describe('npm run play, streamed output', () => {
  it('writes the same Kiosk trajectory streamed (.csv, .jsonl) as whole (.json, the format of the fixtures)', async () => {
    const out = (ext: string) => join(dir, `kiosk.${ext}`);
    const args = (ext: string) => [KIOSK, '--events', KIOSK_EVENTS, '--duration', '3.5', '--out', out(ext)];
    const [csv, jsonl, json] = await Promise.all([run(...args('csv')), run(...args('jsonl')), run(...args('json'))]);
    for (const r of [csv, jsonl, json])
      expect(r).toMatchObject({ code: 0, stdout: expect.stringMatching(/^wrote 211 frames \(3\.50 s, ended in Greeting\) to /) });
    const whole = await playFile({ program: KIOSK, events: KIOSK_EVENTS, duration: 3.5, out: null, rate: 60 });
    expect(readFileSync(out('csv'), 'utf8')).toBe(trajectoryToCsv(whole));
    expect(readFileSync(out('json'), 'utf8')).toBe(trajectoryToJson(whole));
    const [header, ...lines] = readFileSync(out('jsonl'), 'utf8')
      .split('\n')
      .filter(Boolean)
      .map((l) => JSON.parse(l));
    const { program, robot, seed, jointNames } = whole;
    expect(header).toEqual({ format: 'brio.trajectory.lines', version: 1, program, robot, seed, jointNames, rate: 60 });
    const strip = ({ type: _, ...rest }: { type: string }) => rest;
    expect(lines.filter((l) => l.type === 'frame').map(strip)).toEqual(whole.frames);
    expect(lines.filter((l) => l.type === 'log').map(strip)).toEqual(whole.log);
    // Each log line follows the frame it is listed in.
    let t = -1;
    for (const l of lines) {
      if (l.type === 'frame') t = l.t;
      else expect(l.time).toBeLessThanOrEqual(t + 1e-9);
    }
  }, 120_000);

  for (const signal of ['SIGTERM', 'SIGINT'] as const) {
    it(`keeps the rows solved before a ${signal}, whole, and exits with one line`, async () => {
      const out = join(dir, `long-${signal}.csv`);
      const { child, exit } = play([KIOSK, '--duration', '3600', '--out', out]);
      const rows = () => {
        try {
          return readFileSync(out, 'utf8').split('\n').length - 2;
        } catch {
          return 0;
        }
      };
      while (rows() < 120) await new Promise((r) => setTimeout(r, 50));
      child.kill(signal);
      const r = await exit;
      expect(r.code).toBe(signal === 'SIGINT' ? 130 : 143);
      expect(r.stderr.trim().split('\n').at(-1)).toMatch(
        new RegExp(`^play: stopped by ${signal}: wrote \\d+ frames \\([\\d.]+ s, ended in Idle\\) to ${out}$`),
      );
      const text = readFileSync(out, 'utf8');
      expect(text.endsWith('\n')).toBe(true);
      const [header, ...body] = text.trimEnd().split('\n');
      const columns = header.split(',').length;
      expect(body.length).toBeGreaterThanOrEqual(120);
      expect(body.length).toBeLessThan(3600 * 60);
      body.forEach((line, k) => {
        const cells = line.split(',');
        expect(cells.length).toBe(columns);
        expect(Number(cells[0])).toBeCloseTo(k / 60, 6);
        for (const c of cells.slice(3)) expect(Number.isFinite(Number(c))).toBe(true);
      });
      // The same values as a short whole run, row for row.
      const short = trajectoryToCsv(await playFile({ program: KIOSK, events: null, duration: 2, out: null, rate: 60 }))
        .trimEnd()
        .split('\n');
      const n = Math.min(short.length, body.length + 1) - 1;
      expect(text.split('\n').slice(0, n)).toEqual(short.slice(0, n));
    }, 120_000);
  }
});

describe('npm run play, exit codes', () => {
  it('0 on success, 1 for a bad program, 2 for bad arguments or files, with one line', async () => {
    const events = (name: string, content: unknown) => {
      const path = join(dir, `${name}.json`);
      writeFileSync(path, JSON.stringify(content));
      return path;
    };
    const notList = events('not-list', { t: 1, event: 'a' });
    const noT = events('no-t', [{ t: 1, event: 'a' }, { event: 'b' }]);
    const negative = events('negative', [{ t: -2, event: 'a' }]);
    const noEvent = events('no-event', [
      { t: 1, event: 'a' },
      { t: 2, event: 'b' },
      { t: 3, event: 7 },
    ]);
    const notObject = events('not-object', [3]);
    const cases: [string[], number, string | RegExp][] = [
      [[KIOSK, '--duration', '0.1', '--out', join(dir, 'ok.csv')], 0, /^wrote 7 frames \(0\.10 s, ended in Power On\) to /],
      [
        ['package.json', '--duration', '1'],
        1,
        'play: package.json is not a valid program: $.format: must be "brio.program" (found undefined): this is not a Brio program',
      ],
      [[KIOSK, '--duration', '1', '--rate', '1e7'], 2, 'play: --rate must be a number above 0 and at most 1000, got "1e7"'],
      [[KIOSK, '--duration', '1', '--speed', '2'], 2, /^play: unknown option --speed \(usage: npm run play -- /],
      [[KIOSK, '--duration', '1', '--out', 'x.txt'], 2, 'play: --out must end in .csv, .jsonl or .json, got "x.txt"'],
      [
        [KIOSK, '--duration', '1', '--out', join(dir, 'no-such', 'x.csv')],
        2,
        `play: cannot write the output file ${join(dir, 'no-such', 'x.csv')}: no such folder`,
      ],
      [['no-such.brio.json', '--duration', '1'], 2, 'play: cannot read the program file no-such.brio.json: no such file'],
      [[KIOSK, '--duration', '1', '--events', 'no-such.json'], 2, /^play: cannot read the events file .*no-such\.json: no such file$/],
      [[KIOSK, '--duration', '1', '--events', notList], 2, `play: bad events file ${notList}: it must hold a JSON list of { "t": seconds, "event": label }`],
      [[KIOSK, '--duration', '1', '--events', noT], 2, `play: bad events file ${noT}: event [1]: "t" must be a number of seconds ≥ 0, got undefined`],
      [[KIOSK, '--duration', '1', '--events', negative], 2, `play: bad events file ${negative}: event [0]: "t" must be a number of seconds ≥ 0, got -2`],
      [[KIOSK, '--duration', '1', '--events', noEvent], 2, `play: bad events file ${noEvent}: event [2]: "event" must be a non-empty label, got 7`],
      [
        [KIOSK, '--duration', '1', '--events', notObject],
        2,
        `play: bad events file ${notObject}: event [0] must be an object { "t": seconds, "event": label }`,
      ],
    ];
    const results = await Promise.all(cases.map(([args]) => run(...args)));
    results.forEach((r, i) => {
      const [args, code, line] = cases[i];
      expect({ args, code: r.code }).toEqual({ args, code });
      if (code === 0) return expect(r.stdout).toMatch(line);
      const lines = r.stderr.trimEnd().split('\n');
      expect(lines).toHaveLength(1);
      if (typeof line === 'string') expect(lines[0]).toBe(line);
      else expect(lines[0]).toMatch(line);
    });
  }, 120_000);
});
