import { describe, expect, it } from 'vitest';
import type { SolverState } from '../solver/types';
import { TrajectoryRecorder, trajectoryToCsv } from './trajectory';
import { trajectoryLines } from './trajectoryStream';

const state = (joints: number[]): SolverState =>
  ({ jointValues: joints, origin: { translation: [0, 0, 0], rotation: [0, 0, 0, 1] } }) as unknown as SolverState;

/** Three frames; an event arrives between the second and third, at the second's time. */
function record(onEach: (rec: TrajectoryRecorder) => void) {
  const rec = new TrajectoryRecorder({ program: 'p', robot: 'r', seed: 1, jointNames: ['j'] });
  onEach(rec);
  rec.add(0, 'a', [{ time: 0, kind: 'start', stateId: 'a' }], state([0]));
  onEach(rec);
  rec.add(0.5, 'a', [], state([1]));
  onEach(rec);
  rec.add(1, 'b', [{ time: 0.5, kind: 'transition', transitionId: 't', from: 'a', to: 'b', trigger: { type: 'event', label: 'go' } }], state([2]));
  onEach(rec);
  return rec;
}

describe('streamed trajectory', () => {
  it('hands out each frame once, only when no later frame can add to its events', () => {
    const taken: number[][] = [];
    const rec = record((r) => taken.push(r.takeFinal().frames.map((f) => f.t)));
    expect(taken).toEqual([[], [], [0], [0.5]]);
    const rest = rec.takeFinal(true);
    expect(rest.frames.map((f) => f.t)).toEqual([1]);
    expect(rest.log).toEqual([]);
    expect(rec.takeFinal(true)).toEqual({ frames: [], log: [] });
  });

  it('gives the CSV of a whole run, line by line, and JSON Lines with each log entry after its frame', () => {
    const meta = { program: 'p', robot: 'r', seed: 1, jointNames: ['j'], rate: 2 };
    for (const format of ['csv', 'jsonl'] as const) {
      const lines = trajectoryLines(format);
      let text = lines.header(meta);
      const rec = record((r) => {
        const { frames, log } = r.takeFinal();
        text += lines.chunk(frames, log);
      });
      const { frames, log } = rec.takeFinal(true);
      text += lines.chunk(frames, log);
      if (format === 'csv') expect(text).toBe(trajectoryToCsv(rec.result()));
      else {
        const kinds = text
          .trimEnd()
          .split('\n')
          .map((l) => JSON.parse(l))
          .map((o) => (o.type === 'frame' ? `frame ${o.t}` : o.type === 'log' ? `log ${o.kind}` : o.format));
        expect(kinds).toEqual(['brio.trajectory.lines', 'frame 0', 'log start', 'frame 0.5', 'log transition', 'frame 1']);
      }
    }
  });
});
