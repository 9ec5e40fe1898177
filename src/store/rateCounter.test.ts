import { describe, expect, it } from 'vitest';
import { RateCounter } from './rateCounter';

describe('RateCounter', () => {
  it('counts the events of the last second, dropping to 0 when they stop', () => {
    const c = new RateCounter();
    let n = 0;
    for (let k = 0; k < 120; k++) n = c.tick(k * (1000 / 60)); // two seconds at 60 per second
    expect(n).toBe(60);
    expect(c.rate(119 * (1000 / 60) + 500)).toBe(30);
    expect(c.rate(10_000)).toBe(0);
  });
});
