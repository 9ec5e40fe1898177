import { describe, expect, it } from 'vitest';
import { FixedRateLoop, type LoopClock } from './fixedRateLoop';

/** A clock whose time moves only when the test says (timers fire in order as time passes them). */
function manualClock() {
  let t = 0;
  let timers: { at: number; fn: () => void; id: number }[] = [];
  let nextId = 1;
  const clock: LoopClock = {
    now: () => t,
    setTimer: (fn, ms) => {
      const id = nextId++;
      timers.push({ at: t + ms, fn, id });
      return id;
    },
    clearTimer: (h) => (timers = timers.filter((x) => x.id !== h)),
  };
  const advance = (ms: number, workPerTick = 0) => {
    const end = t + ms;
    for (;;) {
      timers.sort((a, b) => a.at - b.at);
      const next = timers[0];
      if (!next || next.at > end) break;
      timers.shift();
      t = Math.max(t, next.at);
      next.fn();
      t += workPerTick;
    }
    t = Math.max(t, end);
  };
  return { clock, advance };
}

describe('FixedRateLoop', () => {
  it('ticks 60 times a second with dt = 1/60 when ticks are quick', () => {
    const { clock, advance } = manualClock();
    const ticks: [number, number][] = [];
    const loop = new FixedRateLoop((dt, dropped) => ticks.push([dt, dropped]), 60, clock);
    loop.start();
    advance(1000.5);
    expect(ticks).toHaveLength(60);
    expect(ticks.every(([dt, d]) => Math.abs(dt - 1 / 60) < 1e-12 && d === 0)).toBe(true);
    loop.stop();
    advance(1000);
    expect(ticks).toHaveLength(60);
  });

  it('drops the steps it cannot make instead of queueing them, and keeps wall time', () => {
    const { clock, advance } = manualClock();
    const ticks: [number, number][] = [];
    const loop = new FixedRateLoop((dt, dropped) => ticks.push([dt, dropped]), 60, clock);
    loop.start();
    advance(1000, 40); // every tick takes 40 ms of a 16.7 ms budget
    const covered = ticks.reduce((s, [dt]) => s + dt, 0);
    expect(ticks.length).toBeLessThan(30);
    expect(ticks.some(([, d]) => d > 0)).toBe(true);
    expect(covered).toBeGreaterThan(0.9);
    expect(covered).toBeLessThanOrEqual(1.05); // the last 40 ms tick may end past the second
  });

  it('refuses a rate it cannot keep', () => {
    expect(() => new FixedRateLoop(() => {}, 0)).toThrow('between 1 and 1000');
    expect(() => new FixedRateLoop(() => {}, Number.NaN)).toThrow('between 1 and 1000');
  });
});
