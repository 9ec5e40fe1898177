// A fixed-size ring of recent samples (time + a vector), for the plots. Mutable on purpose: it is
// written once per solved frame and read by canvases, never by React state.
export class FrameHistory {
  private times: Float64Array;
  private values: Float64Array[] = [];
  private start = 0;
  private count = 0;
  width = 0;

  constructor(private readonly capacity: number) {
    this.times = new Float64Array(capacity);
  }

  get size() {
    return this.count;
  }

  clear(width = this.width) {
    this.start = 0;
    this.count = 0;
    if (width !== this.width) {
      this.width = width;
      this.values = Array.from({ length: width }, () => new Float64Array(this.capacity));
    }
  }

  push(t: number, values: ArrayLike<number>) {
    if (values.length !== this.width) this.clear(values.length);
    const at = (this.start + this.count) % this.capacity;
    this.times[at] = t;
    for (let i = 0; i < this.width; i++) this.values[i][at] = values[i];
    if (this.count < this.capacity) this.count++;
    else this.start = (this.start + 1) % this.capacity;
  }

  /** Sample `k` (0 = oldest). */
  time(k: number) {
    return this.times[(this.start + k) % this.capacity];
  }

  value(series: number, k: number) {
    return this.values[series][(this.start + k) % this.capacity];
  }

  /** The smallest and largest value of every series. */
  range(): [number, number] {
    let [lo, hi] = [Infinity, -Infinity];
    for (const series of this.values)
      for (let k = 0; k < this.count; k++) {
        const v = series[(this.start + k) % this.capacity];
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
    return [lo, hi];
  }

  latestTime() {
    return this.count ? this.time(this.count - 1) : 0;
  }
}
