import { describe, expect, it } from 'vitest';
import { warmUpInSlices } from './warmUpInSlices';

describe('warmUpInSlices', () => {
  it('runs the whole warm-up in slices, after the delay, with a gap after each', async () => {
    const events: string[] = [];
    const slices: number[] = [];
    const done = await warmUpInSlices(
      (n) => (slices.push(n), events.push(`warm ${n}`)),
      { first: 100, delayMs: 2000, frames: 60, framesPerSlice: 25, gapMs: 40 },
      async (ms) => void events.push(`wait ${ms}`),
    );
    expect(done).toBe(60);
    expect(slices).toEqual([25, 25, 10]);
    expect(events).toEqual(['wait 2000', 'warm 25', 'wait 40', 'warm 25', 'wait 40', 'warm 10', 'wait 40']);
  });
});
