import { describe, expect, it } from 'vitest';
import { WorstFrameWindow } from './worstFrame';

describe('WorstFrameWindow', () => {
  it('is empty before the first frame', () => {
    expect(new WorstFrameWindow(1000).worst(0)).toBeNull();
  });

  it('reports the slowest frame of the window and forgets it once it is older than the span', () => {
    const w = new WorstFrameWindow(1000);
    w.push(0, 0.2);
    w.push(100, 3); // the spike
    w.push(200, 0.1);
    w.push(900, 0.4);
    expect(w.worst(900)).toEqual({ ms: 3, at: 100 });
    expect(w.worst(1099)).toEqual({ ms: 3, at: 100 });
    expect(w.worst(1100)).toEqual({ ms: 0.4, at: 900 }); // the spike left the window
    expect(w.worst(1900)).toBeNull();
  });

  it('matches a brute-force maximum over random frames', () => {
    const w = new WorstFrameWindow(50);
    const frames: { at: number; ms: number }[] = [];
    let seed = 1;
    const rand = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
    for (let i = 0, at = 0; i < 2000; i++) {
      at += rand() * 10;
      const ms = rand() < 0.05 ? 5 * rand() : rand() * 0.3;
      frames.push({ at, ms });
      w.push(at, ms);
      const inWindow = frames.filter((f) => f.at > at - 50);
      expect(w.worst(at)?.ms).toBe(Math.max(...inWindow.map((f) => f.ms)));
    }
  });

  it('keeps the latest of equal frames', () => {
    const w = new WorstFrameWindow(10);
    w.push(0, 1);
    w.push(5, 1);
    expect(w.worst(12)).toEqual({ ms: 1, at: 5 });
  });
});
