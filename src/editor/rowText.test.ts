import type { ReactFlowState } from '@xyflow/react';
import { describe, expect, it, vi } from 'vitest';
import { hasRowText, showTextFor, statesInReach, subscribeRowText } from './rowText';

/** Just what statesInReach reads of React Flow's store: the view and each state's place and size. */
function flowState(transform: [number, number, number], nodes: { id: string; x: number; y: number; width?: number; height?: number }[]): ReactFlowState {
  const nodeLookup = new Map(
    nodes.map((n) => [n.id, { id: n.id, internals: { positionAbsolute: { x: n.x, y: n.y } }, measured: { width: n.width, height: n.height } }]),
  );
  return { transform, width: 1000, height: 600, nodeLookup } as unknown as ReactFlowState;
}

const grid = Array.from({ length: 40 }, (_, i) => ({ id: `s${i}`, x: (i % 10) * 400, y: Math.floor(i / 10) * 300, width: 250, height: 200 }));

describe('statesInReach', () => {
  it('gives no state text below the legible zoom', () => {
    expect(statesInReach(flowState([0, 0, 0.3], grid), 0.4).size).toBe(0);
  });

  it('at 100 % gives text to the states in view and just beyond it, not to the far ones', () => {
    const ids = statesInReach(flowState([0, 0, 1], grid), 0.4);
    // the view is x 0–1000, y 0–600, reached 10 % further each way
    expect([...ids].sort()).toEqual(['s0', 's1', 's10', 's11', 's12', 's2', 's20', 's21', 's22'].sort());
    expect(ids.has('s3')).toBe(false); // starts at x 1200, beyond 1100
    expect(ids.has('s30')).toBe(false); // starts at y 900, beyond 660
  });

  it('follows a pan, and counts a state not measured yet by its corner', () => {
    const panned = statesInReach(flowState([-2400, -600, 1], [...grid, { id: 'new', x: 3000, y: 1000 }]), 0.4);
    expect(panned.has('s0')).toBe(false);
    expect(panned.has('s26')).toBe(true); // x 2400, y 600: the view's top-left corner
    expect(panned.has('new')).toBe(true);
  });
});

describe('showTextFor', () => {
  it('gives text 16 states a frame, keeps it on states left up to 64 in all (the first given, the first to lose it), and tells only the states that change', () => {
    const frames: (() => void)[] = [];
    vi.stubGlobal('requestAnimationFrame', (f: () => void) => frames.push(f));
    const told = new Map<string, number>();
    const ids = Array.from({ length: 80 }, (_, i) => `t${i}`);
    const unsubscribe = ids.map((id) => subscribeRowText(id, () => told.set(id, (told.get(id) ?? 0) + 1)));
    const drain = () => {
      while (frames.length) frames.shift()!();
    };

    showTextFor(new Set(ids.slice(0, 3)));
    expect(ids.filter(hasRowText)).toEqual(['t0', 't1', 't2']);
    expect([...told.keys()]).toEqual(['t0', 't1', 't2']);

    // 37 more wanted, t0 no longer: t0 keeps its text, the rest come 16 a frame
    told.clear();
    showTextFor(new Set(ids.slice(1, 40)));
    expect(hasRowText('t0')).toBe(true);
    expect(ids.filter(hasRowText)).toHaveLength(3 + 16);
    expect(told.size).toBe(16);
    expect(frames).toHaveLength(1);
    frames.shift()!();
    expect(ids.filter(hasRowText)).toHaveLength(3 + 32);
    frames.shift()!();
    expect(ids.filter(hasRowText)).toEqual(ids.slice(0, 40));
    expect(frames).toHaveLength(0);
    expect(told.get('t5')).toBe(1);

    // the same set again changes nothing
    told.clear();
    showTextFor(new Set(ids.slice(1, 40)));
    expect(told.size).toBe(0);

    // 40 others wanted: the 64 kept are those 40 and the last 24 of the states left; t0 lost its text first
    showTextFor(new Set(ids.slice(40)));
    drain();
    expect(ids.filter(hasRowText)).toEqual([...ids.slice(16, 40), ...ids.slice(40)]);
    expect(told.get('t0')).toBe(1);
    expect(told.has('t20')).toBe(false);

    // below the legible zoom no state keeps its text
    showTextFor(new Set());
    expect(ids.filter(hasRowText)).toEqual([]);
    unsubscribe.forEach((u) => u());
    vi.unstubAllGlobals();
  });
});
