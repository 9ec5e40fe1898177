// `--out x.csv|x.jsonl`: the run written as it goes, whole lines only (a killed run leaves complete
// rows). On SIGINT/SIGTERM the run stops between frames, what was solved is written, and the
// process ends with one line and exit code 128 + the signal number (130, 143).
import { closeSync, openSync, writeSync } from 'node:fs';
import { headlessSteps, type HeadlessRun } from '../../src/playback/runHeadless';
import type { TrajectoryFrame, TrajectoryLogEntry, TrajectoryRecorder } from '../../src/playback/trajectory';
import { trajectoryLines, type StreamFormat } from '../../src/playback/trajectoryStream';

export type StreamResult = { frames: number; last: TrajectoryFrame | null; stoppedBy: NodeJS.Signals | null };

/** How often (wall ms) the run lets Node handle signals. */
const YIELD_MS = 20;
const SIGNALS = ['SIGINT', 'SIGTERM'] as const;
export const SIGNAL_EXIT: Record<(typeof SIGNALS)[number], number> = { SIGINT: 130, SIGTERM: 143 };

function writeAll(fd: number, text: string) {
  const bytes = Buffer.from(text);
  for (let done = 0; done < bytes.length;) done += writeSync(fd, bytes, done);
}

/**
 * Runs `run`, writing `out` as it goes; `onLog` sees each log entry as it is written. `pace`, when
 * given, is awaited after every step instead of the short yields (the real-time runner waits for
 * the frame's tick there).
 */
export async function streamRun(
  run: HeadlessRun,
  fd: number,
  format: StreamFormat,
  onLog: (log: TrajectoryLogEntry[]) => void,
  pace?: (recorder: TrajectoryRecorder) => Promise<void>,
): Promise<StreamResult> {
  const lines = trajectoryLines(format);
  let stoppedBy: NodeJS.Signals | null = null;
  const onSignal = (signal: NodeJS.Signals) => (stoppedBy ??= signal);
  for (const s of SIGNALS) process.on(s, onSignal);
  const result: StreamResult = { frames: 0, last: null, stoppedBy: null };
  let recorder: TrajectoryRecorder | null = null;
  const flush = (all: boolean) => {
    const { frames, log } = recorder!.takeFinal(all);
    if (frames.length === 0 && log.length === 0) return;
    writeAll(fd, lines.chunk(frames, log));
    onLog(log);
    result.frames += frames.length;
    result.last = frames.at(-1) ?? result.last;
  };
  const steps = headlessSteps(run);
  try {
    let yielded = performance.now();
    for (let step = steps.next(); !step.done; step = steps.next()) {
      if (!recorder) {
        recorder = step.value;
        writeAll(fd, lines.header({ ...recorder.meta, rate: run.rate ?? 60 }));
      }
      flush(false);
      if (pace) {
        await pace(recorder);
        if (stoppedBy) break;
      } else if (performance.now() - yielded >= YIELD_MS) {
        await new Promise((r) => setImmediate(r));
        yielded = performance.now();
        if (stoppedBy) break;
      }
    }
    if (recorder) flush(true);
  } finally {
    steps.return(undefined as never); // frees the solver if the run was stopped
    for (const s of SIGNALS) process.off(s, onSignal);
    if (fd > 2) closeSync(fd); // stdout stays open
  }
  result.stoppedBy = stoppedBy;
  return result;
}

/** Opens the output file for writing: its descriptor, or why it cannot be written. */
export function openOut(path: string): number | string {
  try {
    return openSync(path, 'w');
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    return code === 'ENOENT' ? 'no such folder' : code === 'EISDIR' ? 'it is a folder' : (e as Error).message;
  }
}
