import { describe, expect, it } from 'vitest';
import { LatestOnly } from './latestOnly';

describe('LatestOnly', () => {
  it('runs the first and the newest request, dropping the ones in between', async () => {
    const started: number[] = [];
    const slot = new LatestOnly(async (n: number) => {
      started.push(n);
      await new Promise((r) => setTimeout(r, 5));
      return n * 10;
    });
    const results = await Promise.all([1, 2, 3, 4].map((n) => slot.run(n)));
    expect(results).toEqual([10, null, null, 40]);
    expect(started).toEqual([1, 4]);
  });

  it('passes a failure to its caller and keeps working', async () => {
    const slot = new LatestOnly(async (n: number) => {
      if (n < 0) throw new Error('negative');
      return n;
    });
    await expect(slot.run(-1)).rejects.toThrow('negative');
    await expect(slot.run(2)).resolves.toBe(2);
  });
});
