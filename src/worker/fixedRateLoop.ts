// Calls `tick` at a fixed rate against a clock, independent of rendering. When a tick runs late
// (a slow solve, a busy thread) the missed steps are not queued: the next tick covers the whole
// elapsed time and reports how many steps it dropped.
export type LoopClock = {
  now: () => number;
  setTimer: (fn: () => void, ms: number) => unknown;
  clearTimer: (handle: unknown) => void;
};

export const realClock: LoopClock = {
  now: () => performance.now(),
  setTimer: (fn, ms) => setTimeout(fn, ms),
  clearTimer: (h) => clearTimeout(h as ReturnType<typeof setTimeout>),
};

/** `dt`: seconds this tick covers (a whole number of periods); `dropped`: periods skipped to keep time. */
export type Tick = (dt: number, dropped: number) => void;

export class FixedRateLoop {
  private handle: unknown = null;
  private origin = 0;
  private done = 0;
  private hz: number;

  constructor(
    private readonly tick: Tick,
    hz: number,
    private readonly clock: LoopClock = realClock,
  ) {
    this.hz = FixedRateLoop.checkRate(hz);
  }

  static checkRate(hz: number): number {
    if (!(Number.isFinite(hz) && hz >= 1 && hz <= 1000)) throw new Error(`the solve rate must be between 1 and 1000 per second, got ${hz}`);
    return hz;
  }

  get rate() {
    return this.hz;
  }

  get periodMs() {
    return 1000 / this.hz;
  }

  get running() {
    return this.handle !== null;
  }

  start() {
    if (this.running) return;
    this.origin = this.clock.now();
    this.done = 0;
    this.schedule();
  }

  stop() {
    if (this.handle !== null) this.clock.clearTimer(this.handle);
    this.handle = null;
  }

  setRate(hz: number) {
    this.hz = FixedRateLoop.checkRate(hz);
    if (this.running) {
      this.stop();
      this.start();
    }
  }

  private schedule() {
    const next = this.origin + (this.done + 1) * this.periodMs;
    this.handle = this.clock.setTimer(() => this.wake(), Math.max(0, next - this.clock.now()));
  }

  private wake() {
    // (the epsilon keeps 1000 ms / (1000/60 ms) from rounding down to 59)
    const due = Math.floor((this.clock.now() - this.origin) / this.periodMs + 1e-9) - this.done;
    if (due > 0) {
      this.done += due;
      try {
        this.tick(due / this.hz, due - 1);
      } catch (e) {
        this.handle = null;
        throw e;
      }
    }
    if (this.handle !== null) this.schedule();
  }
}
