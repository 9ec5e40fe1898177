// The safety layer between playback and a robot link, the same in the studio and the headless
// runner. Nothing is published until the link is armed; arming checks the link, the playback
// speed and the program's joint names against the ones the robot reports. Publishing stops at
// once (the link disarms and says why) on a lost link, a solver that fell behind its budget, the
// end of the program, a stopped run, a speed other than ×1 or a command the link could not send.
// Re-arming is always the designer's act.
// "Fell behind": a gap of MAX_GAP_MS without a command, or more than MAX_DROPPED_PER_SECOND steps
// skipped in the last second (checked while playing, from the run's first command on). A few late
// solves are not: the loop then covers the elapsed time in one step, which the solver still bounds
// by the joints' velocity limits, so the command stays within them; a position-controlled robot
// holds meanwhile.
import { RateCounter } from '../store/rateCounter';
import { commandVelocities } from './jointCommand';
import type { RobotLink, Unsubscribe } from './types';

/** One solved frame as the commander sees it. */
export type CommandFrame = {
  jointNames: readonly string[];
  positions: ArrayLike<number>;
  /** Solver time (s): velocities are the change over it. */
  solverTime: number;
  mode: 'preview' | 'playing' | 'paused' | 'ended';
  speed: number;
  overrun: { budgetMs: number; solveMs: number; droppedSteps: number } | null;
};

export type ArmResult = { ok: true } | { ok: false; message: string };

export type CommanderOptions = {
  /** Commands per second, or null for every solved frame. */
  rateHz?: number | null;
  /** Milliseconds for the publish-rate counter (`performance.now` by default). */
  now?: () => number;
  /** Seconds since the epoch, the commands' stamp (`Date.now() / 1000` by default). */
  wallClock?: () => number;
};

/** The longest the robot may go without a command before publishing stops (ms). */
export const MAX_GAP_MS = 250;
/** Skipped steps in one second (a quarter at 60 Hz) beyond which the solver is taken to have fallen behind. */
export const MAX_DROPPED_PER_SECOND = 15;

const list = (names: readonly string[], max = 6) =>
  names
    .slice(0, max)
    .map((n) => `"${n}"`)
    .join(', ') + (names.length > max ? ` and ${names.length - max} more` : '');

/** Why the program's joints cannot drive this robot, or null when every one of them is the robot's. */
export function jointMismatch(programJoints: readonly string[], robotJoints: readonly string[]): string | null {
  const robot = new Set(robotJoints);
  const missing = programJoints.filter((n) => !robot.has(n));
  if (!missing.length) return null;
  return `the robot has no joint${missing.length > 1 ? 's' : ''} named ${list(missing)} (of the program's ${programJoints.length}); it reports ${robotJoints.length}: ${list(robotJoints)}`;
}

export class LinkCommander {
  armed = false;
  /** Why publishing stopped or arming was refused, in words (null when nothing went wrong). */
  message: string | null = null;
  /** The joint names in the robot's last joint state (null before one arrived). */
  robotJoints: string[] | null = null;
  rateHz: number | null;
  private previous: { positions: number[]; time: number } | null = null;
  private sawRun = false;
  private readonly rate = new RateCounter();
  private dropped = new RateCounter();
  private readonly listeners = new Set<() => void>();
  private readonly unsubscribe: Unsubscribe[];
  private readonly now: () => number;
  private readonly wallClock: () => number;

  constructor(
    private readonly link: RobotLink,
    options: CommanderOptions = {},
  ) {
    this.rateHz = options.rateHz ?? null;
    this.now = options.now ?? (() => performance.now());
    this.wallClock = options.wallClock ?? (() => Date.now() / 1000);
    this.unsubscribe = [
      link.onStatus((s) => {
        if (s.phase !== 'connected') this.robotJoints = null;
        if (this.armed && s.phase !== 'connected')
          this.halt(s.phase === 'lost' ? `${s.message}: stopped publishing` : 'the link was closed: stopped publishing');
      }),
      link.onJoints((sample) => {
        if (this.robotJoints?.length !== sample.names.length || this.robotJoints.some((n, i) => n !== sample.names[i])) {
          this.robotJoints = sample.names;
          this.notify();
        }
      }),
    ];
  }

  onChange(listener: () => void): Unsubscribe {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Arms the link for `programJoints` at playback `speed`, or says why not. */
  arm(programJoints: readonly string[], speed: number): ArmResult {
    const refuse = (message: string): ArmResult => {
      this.message = message;
      this.notify();
      return { ok: false, message };
    };
    const s = this.link.status();
    if (s.phase !== 'connected') return refuse('connect to the robot first');
    if (!s.canPublish) return refuse(`${s.serverName} does not accept client publishing in JSON (it offers ${s.capabilities.join(', ') || 'nothing'})`);
    if (!this.robotJoints) return refuse('no joint states from the robot yet: its joint names cannot be checked');
    const mismatch = jointMismatch(programJoints, this.robotJoints);
    if (mismatch) return refuse(`cannot arm: ${mismatch}`);
    if (speed !== 1) return refuse(`playback runs at ×${speed}: a robot is only commanded at ×1`);
    this.armed = true;
    this.message = null;
    this.previous = null;
    this.sawRun = false;
    this.dropped = new RateCounter(); // steps skipped before arming do not count
    this.notify();
    return { ok: true };
  }

  /** Stops publishing at once, saying why. */
  halt(reason: string) {
    const changed = this.armed || this.message !== reason;
    this.armed = false;
    this.previous = null;
    this.message = reason;
    if (changed) this.notify();
  }

  /** Takes one solved frame; publishes it when armed and nothing forbids it. Returns whether it was sent. */
  frame(f: CommandFrame): boolean {
    if (!this.armed) return false;
    const stop = this.stopReason(f);
    if (stop) {
      this.halt(`${stop}: stopped publishing`);
      return false;
    }
    if (f.mode !== 'playing') return false;
    this.sawRun = true;
    const prev = this.previous && this.previous.time < f.solverTime ? this.previous : null;
    if (prev && this.rateHz && f.solverTime - prev.time < 1 / this.rateHz - 1e-6) return false;
    const positions = Array.from(f.positions);
    const velocities = commandVelocities(positions, prev?.positions ?? null, prev ? f.solverTime - prev.time : 0);
    if (!this.link.publishJoints({ names: [...f.jointNames], positions, velocities, stamp: this.wallClock() })) {
      // A link found closing has already said so (its status halted us); otherwise say why here.
      if (this.armed) this.halt('the link could not send a command (the server is not reading): stopped publishing');
      return false;
    }
    this.previous = { positions, time: f.solverTime };
    this.rate.tick(this.now());
    return true;
  }

  /** What in this frame forbids publishing, or null. Preview before any run frame just waits (armed, then Play). */
  private stopReason(f: CommandFrame): string | null {
    if (f.mode === 'ended') return 'the program ended';
    if (f.mode === 'preview') return this.sawRun ? 'playback stopped' : null;
    if (f.speed !== 1) return `playback speed changed to ×${f.speed}`;
    const o = f.overrun;
    // Before the run's first command the robot is not being commanded yet (it holds): a slow first
    // step leaves no gap between commands, so only overruns once commands flow count.
    if (f.mode === 'playing' && this.sawRun && o && o.droppedSteps > 0) {
      const now = this.now();
      for (let i = 0; i < o.droppedSteps; i++) this.dropped.tick(now);
      const gap = (o.droppedSteps + 1) * o.budgetMs;
      const lastSecond = this.dropped.rate(now);
      if (gap >= MAX_GAP_MS || lastSecond > MAX_DROPPED_PER_SECOND) {
        const what = gap >= MAX_GAP_MS ? `${gap.toFixed(0)} ms without a command` : `${lastSecond} steps skipped in the last second`;
        return `the solver fell behind its ${o.budgetMs.toFixed(1)} ms budget (${what}; last solve ${o.solveMs.toFixed(1)} ms)`;
      }
    }
    return null;
  }

  /** Commands sent in the last second. */
  publishedPerSecond(): number {
    return this.rate.rate(this.now());
  }

  dispose() {
    this.armed = false;
    for (const u of this.unsubscribe) u();
    this.listeners.clear();
  }

  private notify() {
    for (const l of this.listeners) l();
  }
}
