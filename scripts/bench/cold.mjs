// The cold row set: each row in fresh Node processes (scripts/bench/coldChild.mjs), no untimed pass,
// frames counted from the first. Every process does the same deterministic work per frame, so the
// per-frame minimum over the processes removes what other processes on the shared cores add, and
// keeps what every fresh process pays (compilation, first-use costs, garbage collection).
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { scenarioFile } from './external.mjs';
import { quantile } from './stats.mjs';

const child = fileURLToPath(new URL('./coldChild.mjs', import.meta.url));

/** Runs `row` in `processes` fresh processes; `before`: as the package ran before issue 15 (coldChild.mjs). */
export function runCold(row, { processes = 3, before = false } = {}) {
  const file = scenarioFile(row);
  const args = [child, file, ...(before ? ['--before'] : [])];
  const runs = Array.from({ length: processes }, () => JSON.parse(execFileSync('node', args, { maxBuffer: 1 << 28, encoding: 'utf8' })));
  const first = runs[0];
  if (runs.some((r) => JSON.stringify(r.positions) !== JSON.stringify(first.positions)))
    throw new Error(`${row.robot} ${row.scenario}: cold runs differ (not deterministic)`);
  const quiet = first.timesMs.map((_, i) => Math.min(...runs.map((r) => r.timesMs[i])));
  return {
    positions: first.positions,
    loadMs: quantile(
      runs.map((r) => r.loadMs),
      0.5,
    ),
    warmUpMs: quantile(
      runs.map((r) => r.warmUpMs),
      0.5,
    ),
    first: first.timesMs,
    quiet,
  };
}

/** The cold table's columns for one row; `warmMedian`: the same row's warm median (ms). */
export function coldColumns(c, warmMedian, round) {
  return {
    load_ms: round(c.loadMs, 1),
    warm_up_ms: round(c.warmUpMs, 1),
    first_frame_ms: round(c.quiet[0]),
    cold_median_ms: round(quantile(c.first, 0.5)),
    cold_p99_ms: round(quantile(c.quiet, 0.99)),
    cold_max_ms: round(Math.max(...c.quiet)),
    cold_p99_single_ms: round(quantile(c.first, 0.99)),
    cold_max_single_ms: round(Math.max(...c.first)),
    warm_median_ms: round(warmMedian),
    cold_over_warm: round(quantile(c.first, 0.5) / warmMedian, 2),
  };
}
