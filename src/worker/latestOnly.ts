// Runs one async job at a time; while one runs, only the newest request waits. A waiting request
// that a newer one replaces resolves to null (stale), so bursts (a dragged gizmo, rendering frames)
// never build a queue.
export class LatestOnly<I, O> {
  private running = false;
  private waiting: { input: I; resolve: (r: O | null) => void; reject: (e: unknown) => void } | null = null;

  constructor(private readonly job: (input: I) => Promise<O>) {}

  run(input: I): Promise<O | null> {
    if (this.running) {
      this.waiting?.resolve(null);
      return new Promise((resolve, reject) => {
        this.waiting = { input, resolve, reject };
      });
    }
    return this.start(input);
  }

  /** Resolves a waiting request to null. */
  drop() {
    this.waiting?.resolve(null);
    this.waiting = null;
  }

  private async start(input: I): Promise<O> {
    this.running = true;
    try {
      return await this.job(input);
    } finally {
      this.running = false;
      const next = this.waiting;
      this.waiting = null;
      if (next) this.start(next.input).then(next.resolve, next.reject);
    }
  }
}
