// Starts the stand-in robot (scripts/robot/stand_in_robot.py, the Foxglove SDK's own server) for a
// test, on a port of the 8766–8770 range, and reads what it received. Used by vitest and Playwright.
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../../', import.meta.url));
const python = join(root, '.venv-robot', 'bin', 'python');

/** One command the robot received: wall time (s since the epoch) it arrived, and the message. */
export type ReceivedCommand = { t: number; name: string[]; position: number[]; velocity: number[] };

export type StandInOptions = { port: number; urdf?: string; script?: string; lag?: number };

export class StandInRobot {
  readonly url: string;
  readonly record: string;
  private child: ChildProcess | null = null;
  private exited: Promise<void> = Promise.resolve();

  constructor(readonly options: StandInOptions) {
    if (!existsSync(python)) throw new Error('the stand-in robot is not installed: run node scripts/setup.mjs --with-robot-link');
    this.url = `ws://127.0.0.1:${options.port}`;
    this.record = join(mkdtempSync(join(tmpdir(), 'brio-robot-')), 'commands.jsonl');
  }

  /** Starts the server and resolves once it serves (its `{"ready": port}` line). */
  async start(): Promise<this> {
    const o = this.options;
    const args = [
      join(root, 'scripts/robot/stand_in_robot.py'),
      '--urdf',
      join(root, o.urdf ?? 'robots/pepper/pepper.urdf'),
      '--port',
      String(o.port),
      '--record',
      this.record,
    ];
    if (o.script) args.push('--script', o.script);
    if (o.lag) args.push('--lag', String(o.lag));
    const child = spawn(python, args, { stdio: ['pipe', 'pipe', 'pipe'] });
    this.child = child;
    this.exited = new Promise((done) => child.on('exit', () => done()));
    let output = '';
    await new Promise<void>((ready, fail) => {
      const timer = setTimeout(() => fail(new Error(`the stand-in robot did not start within 15 s:\n${output}`)), 15_000);
      child.stderr!.on('data', (d) => (output += d));
      child.stdout!.on('data', (d) => {
        output += d;
        if (output.includes('"ready"')) {
          clearTimeout(timer);
          ready();
        }
      });
      child.on('exit', (code) => {
        clearTimeout(timer);
        fail(new Error(`the stand-in robot exited (${code}) before serving:\n${output}`));
      });
    });
    return this;
  }

  /** Publishes `label` on the robot's event topic. */
  event(label: string) {
    this.child?.stdin?.write(`event ${label}\n`);
  }

  /** Holds the robot's joint states back (false) or resumes them (true). */
  jointStates(on: boolean) {
    this.child?.stdin?.write(`states ${on ? 'on' : 'off'}\n`);
  }

  /** Every command received so far (since the robot was created, across restarts). */
  commands(): ReceivedCommand[] {
    if (!existsSync(this.record)) return [];
    return readFileSync(this.record, 'utf8')
      .split('\n')
      .filter(Boolean)
      .map((l) => JSON.parse(l) as ReceivedCommand);
  }

  /** Commands that arrived after `wallMs` (Date.now() of the action). */
  commandsAfter(wallMs: number): ReceivedCommand[] {
    return this.commands().filter((c) => c.t * 1000 > wallMs);
  }

  /** Stops the server (the robot "goes away"); resolves once the process is gone. */
  async stop() {
    const child = this.child;
    this.child = null;
    if (!child || child.exitCode !== null) return;
    child.stdin?.write('quit\n');
    const killer = setTimeout(() => child.kill('SIGKILL'), 3000);
    await this.exited;
    clearTimeout(killer);
  }
}

/** Received commands per second over the span they arrived in. */
export function receivedRate(commands: ReceivedCommand[]): number {
  if (commands.length < 2) return 0;
  return (commands.length - 1) / (commands.at(-1)!.t - commands[0].t);
}
