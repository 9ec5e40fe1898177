// `npm run play -- <program.brio.json> --events <events.json> --duration <s> --out <file.csv|jsonl|json>`
// Runs a program headless with the real wasm solver, as the studio plays it. Loaded by play.mjs.
// `--realtime [--link ws://host:port]` paces it by the wall clock and drives a robot (realtime.ts).
// Exit codes: 0 done, 1 a program, robot, link or solver problem, 2 bad arguments or unreadable files,
// 130/143 stopped by SIGINT/SIGTERM (a .csv/.jsonl output keeps the frames solved until then);
// a real-time run stopped by a signal stops publishing first and exits 0.
import { readFileSync, writeFileSync } from 'node:fs';
import { extname, resolve } from 'node:path';
import { compileForRobot } from '../../src/playback/compileForRobot';
import { parseEvents, runHeadless, type HeadlessRun, type WorstFrameReport } from '../../src/playback/runHeadless';
import type { TrajectoryLogEntry } from '../../src/playback/trajectory';
import { trajectoryToCsv, trajectoryToJson, type Trajectory } from '../../src/playback/trajectory';
import { parseProgram } from '../../src/program/parseProgram';
import { loadRobot } from '../../src/robots/loadRobot';
import { installNodeDomParser } from '../../src/robots/nodeDom';
import { loadSolverApi, readServedFile } from './nodeSolver';
import { realtimePacer } from './realtime';
import { openOut, SIGNAL_EXIT, streamRun } from './stream';
import { urlProblem } from '../../src/link/foxgloveLink';
import { formatJitter } from '../../src/link/jitter';

export type PlayArgs = { program: string; events: string | null; duration: number; out: string | null; rate: number; realtime?: boolean; link?: string | null };

export class UsageError extends Error {}

const USAGE =
  'usage: npm run play -- <program.brio.json> [--events <events.json>] --duration <seconds> [--out <file.csv|jsonl|json>] [--rate <hz>] [--realtime [--link ws://host:port]]';

/** Longest run (seconds of playback) and highest frame rate (Hz): a run is at most 3.6 million frames. */
export const MAX_DURATION = 3600;
export const MAX_RATE = 1000;

/** What `--help` prints. */
export const HELP = `${USAGE}

Plays a program headless with the real solver, as the studio plays it, and writes one row per solved frame.
  --events <file>     simulated events: [{ "t": seconds, "event": "person approaches" }, ...]
  --duration <s>      seconds of playback (at most ${MAX_DURATION}); with --realtime, until the program ends by default
  --out <file>        .csv or .jsonl (written as it goes) or .json (the whole trajectory); standard output as CSV if left out
  --rate <hz>         solver frames per second of playback (default 60, at most ${MAX_RATE})
  --realtime          paced by the wall clock
  --link <ws://...>   with --realtime: drive a robot over the Foxglove WebSocket protocol
Exit codes: 0 done, 1 a program, robot, link or solver problem, 2 bad arguments or unreadable files.`;

export function parseArgs(argv: string[]): PlayArgs {
  const args: Partial<PlayArgs> & { events: string | null; out: string | null; rate: number } = { events: null, out: null, rate: 60 };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const value = () => {
      const v = argv[++i];
      if (v === undefined) throw new UsageError(`${a} needs a value (${USAGE})`);
      return v;
    };
    if (a === '--events') args.events = value();
    else if (a === '--out') args.out = value();
    else if (a === '--realtime') args.realtime = true;
    else if (a === '--link') {
      args.link = value();
      const problem = urlProblem(args.link);
      if (problem) throw new UsageError(`--link: ${problem}`);
    } else if (a === '--duration' || a === '--rate') {
      const raw = value();
      const n = Number(raw);
      const max = a === '--duration' ? MAX_DURATION : MAX_RATE;
      if (!Number.isFinite(n) || n <= 0 || n > max) throw new UsageError(`${a} must be a number above 0 and at most ${max}, got "${raw.slice(0, 40)}"`);
      if (a === '--duration') args.duration = n;
      else args.rate = n;
    } else if (a.startsWith('--')) throw new UsageError(`unknown option ${a.slice(0, 40)} (${USAGE})`);
    else if (args.program) throw new UsageError(`only one program file, got "${args.program}" and "${a}" (${USAGE})`);
    else args.program = a;
  }
  if (!args.program) throw new UsageError(`no program file given (${USAGE})`);
  if (args.link && !args.realtime) throw new UsageError('--link needs --realtime: a robot is commanded at the pace of the wall clock');
  if (args.duration === undefined && args.realtime) args.duration = MAX_DURATION; // until the program ends or Ctrl-C
  if (args.duration === undefined) throw new UsageError(`--duration is required (${USAGE})`);
  if (args.realtime && args.out && extname(args.out) === '.json') throw new UsageError('--realtime writes as it goes: --out must end in .csv or .jsonl');
  if (args.out && !['.csv', '.jsonl', '.json'].includes(extname(args.out)))
    throw new UsageError(`--out must end in .csv, .jsonl or .json, got "${args.out.slice(0, 200)}"`);
  return args as PlayArgs;
}

function readJson(path: string, what: string): unknown {
  let text: string;
  try {
    text = readFileSync(path, 'utf8');
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    throw new UsageError(
      `cannot read the ${what} ${path}: ${code === 'ENOENT' ? 'no such file' : code === 'EISDIR' ? 'it is a folder' : (e as Error).message}`,
    );
  }
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new UsageError(`the ${what} ${path} is not valid JSON: ${(e as Error).message}`);
  }
}

/** Runs one program file and returns the trajectory (used by the CLI and the tests). */
export async function playFile(args: PlayArgs, onWorstFrame?: HeadlessRun['onWorstFrame']): Promise<Trajectory> {
  return runHeadless(await prepareRun(args, onWorstFrame));
}

/** Reads the events file: a bad one is a bad argument (exit 2), named with its first bad entry. */
function readEvents(path: string) {
  const raw = readJson(resolve(path), 'events file');
  try {
    return parseEvents(raw);
  } catch (e) {
    throw new UsageError(`bad events file ${path}: ${(e as Error).message}`);
  }
}

/** Reads the program, events and robot of a run: everything but solving it. */
export async function prepareRun(args: PlayArgs, onWorstFrame?: HeadlessRun['onWorstFrame']): Promise<HeadlessRun> {
  let text: string;
  try {
    text = readFileSync(resolve(args.program), 'utf8');
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    const why = code === 'ENOENT' ? 'no such file' : code === 'EISDIR' ? 'it is a folder' : (e as Error).message;
    throw new UsageError(`cannot read the program file ${args.program}: ${why}`);
  }
  const parsed = parseProgram(text);
  if (!parsed.ok) {
    const [first, ...more] = parsed.issues;
    throw new Error(`${args.program} is not a valid program: ${first.path}: ${first.message}${more.length ? ` (and ${more.length} more)` : ''}`);
  }
  const events = args.events ? readEvents(args.events) : [];
  const api = await loadSolverApi();
  // A program's own URDF (`{ urdf, name }`) is read with the browser's XML parser (link shapes, axes): jsdom's in Node.
  installNodeDomParser();
  const robot = await loadRobot(parsed.program.robot, {
    fetchBytes: async (url) => readServedFile(url),
    inspect: async (urdf) => api.inspectUrdf(urdf),
  });
  return {
    makeSolver: (config) => new api.Solver(config),
    urdf: robot.urdf,
    program: compileForRobot(parsed.program, robot),
    programName: parsed.program.name,
    robotName: robot.name,
    events,
    duration: args.duration,
    rate: args.rate,
    onWorstFrame,
  };
}

/** The slowest solve of every 5 s, on stderr (stdout may carry the CSV), so a spike shows where it happens. */
const printWorstFrame = (r: WorstFrameReport) =>
  process.stderr.write(`solve ${r.from.toFixed(1)}–${r.to.toFixed(1)} s: worst ${r.worstMs.toFixed(3)} ms at ${r.at.toFixed(2)} s\n`);

const warnRejected = (log: TrajectoryLogEntry[]) => {
  for (const e of log) if (e.kind === 'rejected') console.warn(`warning: at ${e.time.toFixed(3)} s ${e.message}`);
};

const summary = (frames: number, last: { t: number; state: string } | null | undefined, out: string) =>
  `${frames} frames (${last ? last.t.toFixed(2) : 0} s, ended in ${last?.state ?? '—'}) to ${out}`;

/** `--out x.csv|x.jsonl`: streamed as solved. */
async function playStreamed(args: PlayArgs & { out: string }): Promise<number> {
  const run = await prepareRun(args, printWorstFrame);
  const fd = openOut(args.out);
  if (typeof fd === 'string') throw new UsageError(`cannot write the output file ${args.out}: ${fd}`);
  const r = await streamRun(run, fd, extname(args.out) === '.csv' ? 'csv' : 'jsonl', warnRejected);
  if (r.stoppedBy) {
    console.error(`play: stopped by ${r.stoppedBy}: wrote ${summary(r.frames, r.last, args.out)}`);
    return SIGNAL_EXIT[r.stoppedBy as keyof typeof SIGNAL_EXIT];
  }
  console.log(`wrote ${summary(r.frames, r.last, args.out)}`);
  return 0;
}

/** `--realtime`: streamed (to stdout without `--out`), paced by the wall clock, linked when `--link` is given. */
async function playRealtime(args: PlayArgs): Promise<number> {
  const run = await prepareRun(args, printWorstFrame);
  const fd = args.out ? openOut(args.out) : 1;
  if (typeof fd === 'string') throw new UsageError(`cannot write the output file ${args.out}: ${fd}`);
  const pacer = realtimePacer(run, args.link ? { url: args.link } : null);
  const onSignal = (signal: NodeJS.Signals) => pacer.halt(`stopped by ${signal}`); // first thing: no more commands
  for (const s of ['SIGINT', 'SIGTERM'] as const) process.on(s, onSignal);
  try {
    const r = await streamRun(run, fd, args.out && extname(args.out) === '.jsonl' ? 'jsonl' : 'csv', warnRejected, pacer.pace);
    const report = pacer.finish();
    if (args.link)
      console.error(
        `link: ${report.jitter ? formatJitter(report.jitter) : `${report.published} published`}; ${report.stoppedPublishing ?? 'publishing stopped'}`,
      );
    console.error(`play: ${r.stoppedBy ? `stopped by ${r.stoppedBy}: ` : ''}wrote ${summary(r.frames, r.last, args.out ?? 'stdout')}`);
    return 0;
  } finally {
    for (const s of ['SIGINT', 'SIGTERM'] as const) process.off(s, onSignal);
    pacer.finish();
  }
}

export async function main(argv: string[]): Promise<number> {
  if (argv.includes('--help') || argv.includes('-h')) {
    console.log(HELP);
    return 0;
  }
  try {
    const args = parseArgs(argv);
    if (args.realtime) return await playRealtime(args);
    if (args.out && extname(args.out) !== '.json') return await playStreamed(args as PlayArgs & { out: string });
    const trajectory = await playFile(args, printWorstFrame);
    warnRejected(trajectory.log);
    if (args.out) {
      try {
        writeFileSync(args.out, trajectoryToJson(trajectory));
      } catch (e) {
        throw new UsageError(`cannot write the output file ${args.out}: ${(e as Error).message}`);
      }
      console.log(`wrote ${summary(trajectory.frames.length, trajectory.frames.at(-1), args.out)}`);
    } else process.stdout.write(trajectoryToCsv(trajectory));
    return 0;
  } catch (e) {
    console.error(`play: ${e instanceof Error ? e.message : String(e)}`);
    return e instanceof UsageError ? 2 : 1;
  }
}
