// Events per second over the last second (frames arrive in bursts when the page is busy, so a
// count over a sliding window says more than the gap between two of them).
export class RateCounter {
  private times: number[] = [];

  constructor(private readonly windowMs = 1000) {}

  /** Counts one event at `now` (ms) and returns the events in the window ending at `now`. */
  tick(now: number): number {
    this.times.push(now);
    return this.rate(now);
  }

  /** Events in the window ending at `now` (ms); 0 once they stop. */
  rate(now: number): number {
    while (this.times.length && this.times[0] <= now - this.windowMs) this.times.shift();
    return this.times.length;
  }
}
