// The robot link against a real server: the stand-in robot on the Foxglove SDK's own WebSocket
// server (scripts/robot/stand_in_robot.py). The link in Node (status, CDR feedback, events, the
// round-trip probe, arming rules), then `npm run play -- --realtime --link` through the real CLI:
// the robot receives ≥ 55 commands a second with the program's joint names and velocities within
// the URDF limits, a robot event switches the state, Ctrl-C stops publishing first and exits 0.
// The 30 s jitter figure (p99 ≤ 5 ms) runs with BRIO_LINK_SOAK=1: `npm test` runs it as a suite of its
// own after vitest, with nothing else on the cores.
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import WebSocket from 'ws';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseArgs } from '../scripts/play/main';
import { LinkCommander } from '../src/link/commander';
import { FoxgloveLink } from '../src/link/foxgloveLink';
import { DEFAULT_TOPICS, type JointSample, type LinkSocket } from '../src/link/types';
import type { RobotInfo } from '../src/solver/types';
import { receivedRate, StandInRobot } from './helpers/standInRobot';
import { loadWasm, readRobotFile } from './helpers/wasm';

const KIOSK = 'public/examples/kiosk.brio.json';
const nodeSocket = (url: string, protocols: string[]) => new WebSocket(url, protocols) as unknown as LinkSocket;
const until = async (fn: () => boolean, ms = 10_000) => {
  const end = Date.now() + ms;
  while (!fn()) {
    if (Date.now() > end) throw new Error(`timed out after ${ms} ms`);
    await new Promise((r) => setTimeout(r, 20));
  }
};

let pepper: RobotInfo;
let dir: string;
beforeAll(async () => {
  pepper = (await loadWasm()).inspectUrdf(readRobotFile('pepper/pepper.urdf'));
  dir = mkdtempSync(join(tmpdir(), 'brio-link-'));
});

describe('FoxgloveLink against the stand-in robot', () => {
  const robot = new StandInRobot({ port: 8766 });
  const link = new FoxgloveLink(nodeSocket);
  beforeAll(() => robot.start(), 20_000);
  afterAll(async () => {
    link.disconnect();
    await robot.stop();
  });

  it('connects, lists the topics, decodes CDR joint states and events, measures the round trip', async () => {
    const samples: JointSample[] = [];
    const events: string[] = [];
    link.onJoints((s) => samples.push(s));
    link.onEvent((e) => events.push(e));
    link.connect(robot.url, DEFAULT_TOPICS);
    await until(() => samples.length > 5);
    const s = link.status();
    expect(s).toMatchObject({ phase: 'connected', serverName: 'brio stand-in robot', canPublish: true, reconnected: false });
    if (s.phase !== 'connected') return;
    expect(s.topics.map((t) => t.topic).sort()).toEqual(['/brio/events', '/joint_states']);
    expect(s.topics.find((t) => t.topic === '/joint_states')).toEqual({ topic: '/joint_states', schemaName: 'sensor_msgs/msg/JointState', encoding: 'cdr' });
    // Every driven joint of the URDF, at rest at zero.
    const actuated = pepper.joints.filter((j) => j.actuated && !j.mimics).map((j) => j.name);
    expect(new Set(samples[0].names)).toEqual(new Set(actuated));
    expect(samples[0].positions.every((p) => p === 0)).toBe(true);
    expect(Math.abs(samples[0].stamp - Date.now() / 1000)).toBeLessThan(2);
    robot.event('person approaches');
    await until(() => events.length > 0);
    expect(events).toEqual(['person approaches']);
    await until(() => (link.status() as { latencyMs?: number | null }).latencyMs != null, 3000);
    const latency = (link.status() as { latencyMs: number }).latencyMs;
    expect(latency).toBeGreaterThan(0);
    expect(latency).toBeLessThan(500);
  }, 20_000);

  it('arms only for joints the robot has, publishes nothing unarmed or after a halt, and the robot follows', async () => {
    const commander = new LinkCommander(link);
    await until(() => commander.robotJoints !== null);
    const frame = (values: number[], t: number) => ({
      jointNames: ['HeadYaw', 'HeadPitch'],
      positions: values,
      solverTime: t,
      mode: 'playing' as const,
      speed: 1,
      overrun: null,
    });
    const t0 = Date.now();
    expect(commander.frame(frame([0.1, 0.1], 0))).toBe(false); // not armed
    expect(commander.arm(['HeadYaw', 'Gripper'], 1)).toEqual({
      ok: false,
      message: expect.stringMatching(/^cannot arm: the robot has no joint named "Gripper" \(of the program's 2\); it reports 40: "/),
    });
    expect(commander.arm(['HeadYaw', 'HeadPitch'], 2)).toEqual({ ok: false, message: 'playback runs at ×2: a robot is only commanded at ×1' });
    await new Promise((r) => setTimeout(r, 150));
    expect(robot.commandsAfter(t0)).toEqual([]);
    expect(commander.arm(['HeadYaw', 'HeadPitch'], 1)).toEqual({ ok: true });
    const feedback: JointSample[] = [];
    link.onJoints((s) => feedback.push(s));
    for (let k = 1; k <= 30; k++) {
      expect(commander.frame(frame([0.4, -0.2], k / 60))).toBe(true);
      await new Promise((r) => setTimeout(r, 16));
    }
    await until(() => robot.commandsAfter(t0).length === 30);
    const [first, second] = robot.commandsAfter(t0);
    expect(first).toMatchObject({ name: ['HeadYaw', 'HeadPitch'], position: [0.4, -0.2], velocity: [0, 0] });
    expect(second.velocity).toEqual([0, 0]);
    // The robot's joint moved toward the command (first-order lag).
    const yaw = () => feedback.at(-1)!.positions[feedback.at(-1)!.names.indexOf('HeadYaw')];
    await until(() => yaw() > 0.3, 3000);
    commander.halt('stopped by the test');
    const halted = Date.now();
    expect(commander.frame(frame([0.5, 0], 2))).toBe(false);
    await new Promise((r) => setTimeout(r, 150));
    expect(robot.commandsAfter(halted)).toEqual([]);
    expect(commander.message).toBe('stopped by the test');
    commander.dispose();
  }, 20_000);

  it('stops publishing by itself: solver behind its budget, program ended, run stopped, speed changed', async () => {
    if (link.status().phase !== 'connected') link.connect(robot.url, DEFAULT_TOPICS);
    const commander = new LinkCommander(link);
    await until(() => link.status().phase === 'connected' && commander.robotJoints !== null);
    const frame = (over: Partial<Parameters<LinkCommander['frame']>[0]>) => ({
      jointNames: ['HeadYaw'],
      positions: [0],
      solverTime: 1,
      mode: 'playing' as const,
      speed: 1,
      overrun: null,
      ...over,
    });
    const halts = [
      [
        { overrun: { budgetMs: 16.7, solveMs: 300, droppedSteps: 17 } },
        /^the solver fell behind its 16\.7 ms budget \(301 ms without a command; last solve 300\.0 ms\): stopped publishing$/,
      ],
      [{ mode: 'ended' as const }, /^the program ended: stopped publishing$/],
      [{ speed: 2 }, /^playback speed changed to ×2: stopped publishing$/],
    ] as const;
    for (const [over, message] of halts) {
      expect(commander.arm(['HeadYaw'], 1)).toEqual({ ok: true });
      expect(commander.frame(frame({ solverTime: 0.5 }))).toBe(true);
      expect(commander.frame(frame(over))).toBe(false);
      expect(commander.armed).toBe(false);
      expect(commander.message).toMatch(message);
    }
    // A slow first step of the run leaves no gap between commands (none were sent yet): it is sent.
    // One late solve (a step skipped) is not falling behind; preview before the run waits, after it halts.
    expect(commander.arm(['HeadYaw'], 1)).toEqual({ ok: true });
    expect(commander.frame(frame({ mode: 'preview', solverTime: 0.5 }))).toBe(false);
    expect(commander.armed).toBe(true);
    expect(commander.frame(frame({ solverTime: 0.9, overrun: { budgetMs: 16.7, solveMs: 300, droppedSteps: 17 } }))).toBe(true);
    expect(commander.frame(frame({ overrun: { budgetMs: 16.7, solveMs: 20, droppedSteps: 1 } }))).toBe(true);
    expect(commander.frame(frame({ mode: 'preview', solverTime: 2 }))).toBe(false);
    expect(commander.message).toBe('playback stopped: stopped publishing');
    commander.dispose();
  });
});

type Exit = { code: number | null; stdout: string; stderr: string };
function play(args: string[]) {
  const child = spawn(process.execPath, ['scripts/play.mjs', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stdout = '';
  let stderr = '';
  child.stdout.on('data', (d) => (stdout += d));
  child.stderr.on('data', (d) => (stderr += d));
  const exit = new Promise<Exit>((done) => child.on('close', (code) => done({ code, stdout, stderr })));
  return { child, exit, stderr: () => stderr };
}

/** The jitter line the CLI prints: `link: N published at R/s, interval jitter p50 A ms, p99 B ms, max C ms; …`. */
function jitterOf(stderr: string) {
  const m = stderr.match(/link: (\d+) published at ([\d.]+)\/s, interval jitter p50 ([\d.]+) ms, p99 ([\d.]+) ms, max ([\d.]+) ms/);
  if (!m) throw new Error(`no jitter line in:\n${stderr}`);
  return { published: Number(m[1]), rate: Number(m[2]), p50: Number(m[3]), p99: Number(m[4]), max: Number(m[5]) };
}

function checkCommands(robot: StandInRobot, jointNames: string[]) {
  const commands = robot.commands();
  const limits = new Map(pepper.joints.map((j) => [j.name, j.maxVelocity]));
  for (const c of commands) {
    expect(c.name).toEqual(jointNames);
    c.velocity.forEach((v, i) => expect(Math.abs(v)).toBeLessThanOrEqual((limits.get(c.name[i]) ?? Infinity) * (1 + 1e-6)));
  }
  return commands;
}

describe('npm run play -- --realtime --link', () => {
  it('checks the link options', () => {
    expect(parseArgs([KIOSK, '--realtime', '--link', 'ws://10.0.0.2:8765'])).toMatchObject({ realtime: true, link: 'ws://10.0.0.2:8765', duration: 3600 });
    expect(() => parseArgs([KIOSK, '--link', 'ws://127.0.0.1:8765', '--duration', '1'])).toThrow('--link needs --realtime');
    expect(() => parseArgs([KIOSK, '--realtime', '--link', 'http://robot'])).toThrow('--link: "http://robot" must start with ws:// or wss://');
    expect(() => parseArgs([KIOSK, '--realtime', '--link', 'robot:8765'])).toThrow('--link: "robot:8765" must start with ws:// or wss://');
    expect(() => parseArgs([KIOSK, '--realtime', '--out', 'x.json'])).toThrow('--realtime writes as it goes: --out must end in .csv or .jsonl');
  });

  it('drives the stand-in robot at ≥ 55 commands/s within the velocity limits; a robot event switches the state', async () => {
    const robot = await new StandInRobot({ port: 8767, script: '1.5:person approaches' }).start();
    try {
      const out = join(dir, 'linked.csv');
      const r = await play([KIOSK, '--realtime', '--link', robot.url, '--duration', '4', '--out', out]).exit;
      expect(r.code, r.stderr).toBe(0);
      const csv = readFileSync(out, 'utf8').split('\n');
      const jointNames = csv[0].split(',').slice(10);
      const commands = checkCommands(robot, jointNames);
      expect(jointNames.length).toBe(20);
      expect.soft(receivedRate(commands), 'commands per second the robot received').toBeGreaterThanOrEqual(55);
      expect(commands.length).toBeGreaterThanOrEqual(4 * 55);
      const switched = csv.find((l) => l.includes('"""person approaches"" from the robot: Idle → Greeting"'));
      expect(switched, 'the robot event fired the transition').toBeDefined();
      const jitter = jitterOf(r.stderr);
      console.log(`headless realtime, 4 s: robot received ${receivedRate(commands).toFixed(1)}/s; ${JSON.stringify(jitter)}`);
      expect(jitter.published).toBe(commands.length);
    } finally {
      await robot.stop();
    }
  }, 60_000);

  it('Ctrl-C stops publishing first (nothing arrives 100 ms later) and exits 0', async () => {
    const robot = await new StandInRobot({ port: 8768 }).start();
    try {
      const run = play([KIOSK, '--realtime', '--link', robot.url, '--out', join(dir, 'interrupted.csv')]);
      let ended = false;
      void run.exit.then(() => (ended = true));
      await until(() => robot.commands().length > 60 || ended, 50_000).catch((e: Error) => {
        throw new Error(`${e.message}; the robot received ${robot.commands().length} commands; the run's stderr:\n${run.stderr()}`);
      });
      expect(ended, `the run ended before Ctrl-C:\n${run.stderr()}`).toBe(false);
      run.child.kill('SIGINT');
      const signalled = Date.now();
      const r = await run.exit;
      expect(r.code, r.stderr).toBe(0);
      expect(robot.commandsAfter(signalled + 100)).toEqual([]);
      expect(r.stderr).toMatch(/; stopped by SIGINT\n/);
      expect(r.stderr.trim().split('\n').at(-1)).toMatch(/^play: stopped by SIGINT: wrote \d+ frames/);
    } finally {
      await robot.stop();
    }
  }, 60_000);

  it('refuses to start without a robot, with one line and exit 1', async () => {
    const r = await play([KIOSK, '--realtime', '--link', 'ws://127.0.0.1:8769', '--duration', '1']).exit;
    expect(r.code).toBe(1);
    expect(r.stderr.trim().split('\n').at(-1)).toBe('play: cannot reach the robot: no server answered at ws://127.0.0.1:8769');
    const bad = await play([KIOSK, '--link', 'ws://127.0.0.1:8769', '--duration', '1']).exit;
    expect(bad).toMatchObject({ code: 2, stderr: 'play: --link needs --realtime: a robot is commanded at the pace of the wall clock\n' });
  }, 60_000);

  it.runIf(process.env.BRIO_LINK_SOAK === '1')(
    'soak, 30 s: publish interval p99 jitter ≤ 5 ms',
    async () => {
      const robot = await new StandInRobot({ port: 8770 }).start();
      try {
        const r = await play([KIOSK, '--realtime', '--link', robot.url, '--duration', '30', '--out', join(dir, 'soak.csv')]).exit;
        expect(r.code, r.stderr).toBe(0);
        const jitter = jitterOf(r.stderr);
        console.log(`headless realtime, 30 s: ${JSON.stringify(jitter)}`);
        expect(receivedRate(robot.commands())).toBeGreaterThanOrEqual(55);
        expect(jitter.p99).toBeLessThanOrEqual(5);
      } finally {
        await robot.stop();
      }
    },
    120_000,
  );
});
