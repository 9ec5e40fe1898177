// The slowest frame of a sliding time window (the status bar's and the headless runner's "worst
// frame of the last seconds"), kept as a monotone queue: amortised O(1) per frame.

/** The window the studio and the runner report, in milliseconds. */
export const WORST_FRAME_WINDOW_MS = 5000;

export type WorstFrame = { ms: number; at: number };

export class WorstFrameWindow {
  /** Candidates, oldest first, each slower than every later one. */
  private queue: WorstFrame[] = [];

  /** `spanMs`: the window's length, in the unit of the `at` times given (milliseconds). */
  constructor(readonly spanMs = WORST_FRAME_WINDOW_MS) {}

  /** Records a frame that took `ms`, at time `at` (never decreasing). */
  push(at: number, ms: number) {
    const q = this.queue;
    while (q.length && q[q.length - 1].ms <= ms) q.pop();
    q.push({ ms, at });
    this.expire(at);
  }

  /** The slowest frame in (now − span, now], or null when none. */
  worst(now: number): WorstFrame | null {
    this.expire(now);
    return this.queue[0] ?? null;
  }

  clear() {
    this.queue = [];
  }

  private expire(now: number) {
    const q = this.queue;
    let k = 0;
    while (k < q.length && q[k].at <= now - this.spanMs) k++;
    if (k) q.splice(0, k);
  }
}
