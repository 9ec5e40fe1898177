// A trajectory written as the run goes (`npm run play -- … --out x.csv|x.jsonl`): whole lines only,
// so a run stopped at any point leaves a file of complete rows. CSV: the header, then one row per
// frame, as `trajectoryToCsv` writes them. JSON Lines: a header object, then one object per frame
// (`"type": "frame"`) and per log entry (`"type": "log"`, after the frame it is listed in).
import { csvHeader, csvRow, TRAJECTORY_FORMAT, type TrajectoryFrame, type TrajectoryLogEntry } from './trajectory';

export type StreamMeta = { program: string; robot: string; seed: number; jointNames: string[]; rate: number };

export type StreamFormat = 'csv' | 'jsonl';

export type TrajectoryLines = {
  header(meta: StreamMeta): string;
  /** Frames that are final and their log entries (in log order), as lines each ending in "\n". */
  chunk(frames: TrajectoryFrame[], log: TrajectoryLogEntry[]): string;
};

const csv: TrajectoryLines = {
  header: (meta) => csvHeader(meta.jointNames) + '\n',
  chunk: (frames) => frames.map((f) => csvRow(f) + '\n').join(''),
};

const jsonl: TrajectoryLines = {
  header: (meta) => JSON.stringify({ format: `${TRAJECTORY_FORMAT}.lines`, version: 1, ...meta }) + '\n',
  chunk(frames, log) {
    const line = (e: TrajectoryLogEntry) => JSON.stringify({ type: 'log', ...e }) + '\n';
    // Entries logged before the first frame (none in a headless run) come first.
    let next = log.length - frames.reduce((n, f) => n + f.events.length, 0);
    let out = log.slice(0, next).map(line).join('');
    for (const f of frames) {
      out += JSON.stringify({ type: 'frame', ...f }) + '\n';
      for (const end = next + f.events.length; next < end; next++) out += line(log[next]);
    }
    return out;
  },
};

export const trajectoryLines = (format: StreamFormat): TrajectoryLines => (format === 'csv' ? csv : jsonl);
