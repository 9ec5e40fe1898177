// `npm run play -- <program> --realtime [--link ws://host:port]`: the run paced by the wall clock,
// optionally driving a robot over the link (events from the robot fire the program's events).
// Each frame is solved ahead of its tick and published on the tick, so the publish interval does
// not depend on how long a solve took. Ctrl-C (or SIGTERM) stops publishing inside the signal
// handler, then the run writes what it solved, closes the link and exits 0.
import WebSocket from 'ws';
import type { HeadlessRun } from '../../src/playback/runHeadless';
import type { SessionFrame } from '../../src/playback/session';
import type { TrajectoryRecorder } from '../../src/playback/trajectory';
import { LinkCommander } from '../../src/link/commander';
import { FoxgloveLink } from '../../src/link/foxgloveLink';
import { DEFAULT_TOPICS, type LinkSocket, type LinkStatus } from '../../src/link/types';
import { intervalJitter, type JitterReport } from '../../src/link/jitter';

export type RealtimeLink = { url: string; connectTimeoutMs?: number };
export type RealtimeReport = { published: number; jitter: JitterReport | null; stoppedPublishing: string | null };

const nodeSocket = (url: string, protocols: string[]) => new WebSocket(url, protocols) as unknown as LinkSocket;

const describeStatus = (s: LinkStatus) =>
  s.phase === 'connected' ? `connected to ${s.serverName}` : s.phase === 'idle' ? 'closed' : s.phase === 'connecting' ? `connecting to ${s.url}` : s.message;

/** Waits until `fn` is true (checked every 20 ms) or `ms` pass; returns whether it became true. */
async function waitFor(fn: () => boolean, ms: number): Promise<boolean> {
  const end = performance.now() + ms;
  while (!fn()) {
    if (performance.now() > end) return false;
    await new Promise((r) => setTimeout(r, 20));
  }
  return true;
}

/** Sleeps until `due` (performance.now ms): timers to within ~2 ms, then short yields (I/O still runs). */
async function sleepUntil(due: number) {
  for (let left = due - performance.now(); left > 0; left = due - performance.now()) {
    if (left > 2.5) await new Promise((r) => setTimeout(r, Math.min(left - 2, 50)));
    else await new Promise((r) => setImmediate(r));
  }
}

export type Pacer = {
  /** Awaited after each step of the run: first connects and arms, then waits for each frame's tick and publishes it. */
  pace: (recorder: TrajectoryRecorder) => Promise<void>;
  /** Stops publishing at once (called from the signal handler). */
  halt: (why: string) => void;
  finish: () => RealtimeReport;
};

type Armed = { robot: FoxgloveLink; commander: LinkCommander };

/** Connects, waits for the robot's joint names and arms; throws with the reason if it cannot. */
async function armedLink(link: RealtimeLink, jointNames: readonly string[]): Promise<Armed> {
  const robot = new FoxgloveLink(nodeSocket);
  const commander = new LinkCommander(robot);
  let phase = '';
  robot.onStatus((s) => {
    if (s.phase !== phase) process.stderr.write(`link: ${describeStatus(s)}\n`);
    phase = s.phase;
  });
  robot.connect(link.url, DEFAULT_TOPICS);
  const timeout = link.connectTimeoutMs ?? 10_000;
  const ready = await waitFor(() => robot.status().phase === 'connected' && commander.robotJoints !== null, timeout);
  if (!ready) {
    const s = robot.status();
    robot.disconnect();
    throw new Error(
      s.phase === 'connected' ? `no joint states on ${DEFAULT_TOPICS.feedback} within ${timeout / 1000} s` : `cannot reach the robot: ${describeStatus(s)}`,
    );
  }
  const armed = commander.arm(jointNames, 1);
  if (!armed.ok) {
    robot.disconnect();
    throw new Error(armed.message);
  }
  process.stderr.write(`link: armed, publishing ${jointNames.length} joints on ${DEFAULT_TOPICS.command}\n`);
  return { robot, commander };
}

/** Makes `run` real-time (and linked when `link` is given): fills its live-event and frame hooks, returns the pacer for `streamRun`. */
export function realtimePacer(run: HeadlessRun, link: RealtimeLink | null): Pacer {
  const period = 1000 / (run.rate ?? 60);
  let connected: Armed | null = null;
  const events: string[] = [];
  run.takeLiveEvents = () => events.splice(0);
  let frame: SessionFrame | null = null;
  let solveMs = 0;
  let paced = performance.now();
  run.onFrame = (f) => {
    frame = f;
    solveMs = performance.now() - paced;
  };
  const sent: number[] = [];
  let start: number | null = null;
  let k = 0;
  let report: RealtimeReport | null = null;
  const publish = (f: SessionFrame, jointNames: string[], late: number) => {
    // Later than the next tick: that tick's step was skipped, as the studio's fixed-rate loop counts it.
    const overrun = late > period ? { budgetMs: period, solveMs, droppedSteps: Math.floor(late / period) } : null;
    if (connected?.commander.frame({ jointNames, positions: f.state.jointValues, solverTime: f.solverTime, mode: f.mode, speed: 1, overrun }))
      sent.push(performance.now());
  };
  return {
    pace: async (recorder) => {
      if (!frame) {
        // Before the first frame: the solver is loaded, the joint names known.
        if (link) {
          connected = await armedLink(link, recorder.meta.jointNames);
          connected.robot.onEvent((label) => events.push(label));
        }
        return;
      }
      start ??= performance.now();
      const due = start + k * period;
      k++;
      await sleepUntil(due);
      publish(frame, recorder.meta.jointNames, performance.now() - due);
      paced = performance.now();
    },
    halt: (why) => connected?.commander.halt(why),
    finish: () => {
      if (report) return report;
      if (connected?.commander.armed) connected.commander.halt('the run ended');
      const stoppedPublishing = connected?.commander.message ?? null;
      connected?.commander.dispose();
      connected?.robot.disconnect();
      report = { published: sent.length, jitter: intervalJitter(sent, period), stoppedPublishing };
      return report;
    },
  };
}
