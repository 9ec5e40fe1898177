import { describe, expect, it } from 'vitest';
import { edgeRows, emptyEdgeCache, nextTable, type RectTable, type StateRect } from './edgeGeometry';

const lane = { index: 0, count: 1, forward: true, widestLabel: 'after 1 s' };

/** A small deterministic random generator (tests repeat). */
function random(seed: number) {
  return () => (seed = (seed * 1664525 + 1013904223) >>> 0) / 2 ** 32;
}

describe('edgeRows', () => {
  it('keeps its answer (the same array) when only a far state changes', () => {
    const rects: StateRect[] = [
      { id: 'a', x: 0, y: 0, width: 200, height: 100 },
      { id: 'b', x: 400, y: 0, width: 200, height: 100 },
      { id: 'far', x: 5000, y: 5000, width: 200, height: 100 },
    ];
    const t1 = nextTable(null, rects);
    const cache = emptyEdgeCache();
    const first = edgeRows(t1, cache, 'a', 'b', lane);
    expect(first).toEqual([0, 0, 200, 100, 400, 0, 200, 100]);
    const t2 = nextTable(t1, [...rects.slice(0, 2), { id: 'far', x: 5100, y: 5000, width: 200, height: 100 }]);
    expect(t2.version).toBe(t1.version + 1);
    expect(edgeRows(t2, cache, 'a', 'b', lane)).toBe(first);
    // a state moved between the two is an obstacle to route round
    const t3 = nextTable(t2, [...rects.slice(0, 2), { id: 'far', x: 250, y: 0, width: 100, height: 100 }]);
    expect(edgeRows(t3, cache, 'a', 'b', lane)).toEqual([...first, 250, 0, 100, 100]);
  });

  it('is the table itself when nothing changed', () => {
    const t = nextTable(null, [{ id: 'a', x: 0, y: 0, width: 10, height: 10 }]);
    expect(nextTable(t, [{ id: 'a', x: 0, y: 0, width: 10, height: 10 }])).toBe(t);
  });

  it('answers as a fresh look would, over random edits of a canvas', () => {
    const rand = random(7);
    let rects: StateRect[] = Array.from({ length: 60 }, (_, i) => ({ id: `s${i}`, x: rand() * 3000, y: rand() * 2000, width: 200, height: 80 + rand() * 200 }));
    const pairs = Array.from({ length: 40 }, (_, i) => [`s${i}`, `s${(i * 7 + 3) % 60}`] as const);
    const caches = pairs.map(() => emptyEdgeCache());
    let table: RectTable | null = null;
    for (let step = 0; step < 150; step++) {
      const r = rand();
      const i = Math.floor(rand() * rects.length);
      if (r < 0.4) rects = rects.map((s, k) => (k === i ? { ...s, x: s.x + (rand() - 0.5) * 400, y: s.y + (rand() - 0.5) * 300 } : s));
      else if (r < 0.55) rects = rects.map((s, k) => (k === i ? { ...s, height: s.height + 20 } : s));
      else if (r < 0.7) rects = [...rects, { id: `n${step}`, x: rand() * 3000, y: rand() * 2000, width: rand() < 0.5 ? 0 : 200, height: 120 }];
      else if (r < 0.8) rects = rects.filter((_, k) => k !== i);
      else if (r < 0.85) rects = rects.map((s) => ({ ...s, x: s.x + 10 })); // everything moves (an arrange)
      table = nextTable(table, rects);
      pairs.forEach(([a, b], k) => {
        expect(edgeRows(table!, caches[k], a, b, lane)).toEqual(edgeRows(table!, emptyEdgeCache(), a, b, lane));
      });
    }
  });
});
