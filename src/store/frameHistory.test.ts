import { describe, expect, it } from 'vitest';
import { FrameHistory } from './frameHistory';

describe('FrameHistory', () => {
  it('keeps the newest samples in order and restarts when the vector width changes', () => {
    const h = new FrameHistory(3);
    for (let i = 0; i < 5; i++) h.push(i, [i, -i]);
    expect(h.size).toBe(3);
    expect([0, 1, 2].map((k) => h.time(k))).toEqual([2, 3, 4]);
    expect([0, 1, 2].map((k) => h.value(1, k))).toEqual([-2, -3, -4]);
    expect(h.latestTime()).toBe(4);
    h.push(9, [1, 2, 3]);
    expect(h.size).toBe(1);
    expect(h.width).toBe(3);
  });
});
