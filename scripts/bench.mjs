#!/usr/bin/env node
// `npm run bench [-- --json] [-- --only panda,collision-60] [-- --no-lively] [-- --no-cold]
// [-- --no-python] [-- --processes 3] [-- --compare-before]`: times the solver per frame from
// JavaScript on the built wasm package (boundary included), natively, from Python (the `brio`
// package), and the reference lively-tk 1.1.0 from Python on the same URDF, objectives, targets and
// time stamps. Row sets: cold (each row in fresh processes, frames counted from the first, see
// bench/cold.mjs), warm (in this process after one untimed pass; median of one pass, p99 of the
// per-frame minimum over three passes and of one pass) and python (the arm rows: brio against
// lively-tk, both paying the Python boundary; brio's overhead over native from per-frame minima).
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import init, * as wasm from '../solver-wasm/pkg/brio_wasm.js';
import { coldColumns, runCold } from './bench/cold.mjs';
import { buildNative, ensureLively, runBrioPython, runLively, runNative } from './bench/external.mjs';
import { buildScenarios } from './bench/scenarios.mjs';
import { studioScenarios } from './bench/studioScenarios.mjs';
import { clearance, quantile, trackingErrorMm } from './bench/stats.mjs';
import { printTable } from './bench/table.mjs';
import { runWasm } from './bench/wasmRunner.mjs';

const args = process.argv.slice(2);
const flag = (name) => args.includes(name);
const option = (name) => (args.indexOf(name) >= 0 ? args[args.indexOf(name) + 1] : null);
const json = flag('--json');
const withLively = !flag('--no-lively');
const withCold = !flag('--no-cold');
const withPython = !flag('--no-python');
const processes = Number(option('--processes') ?? 3);
const only = option('--only')?.split(',') ?? null;
const root = fileURLToPath(new URL('../', import.meta.url));
const log = (msg) => process.stderr.write(`${msg}\n`);

execFileSync('node', ['scripts/setup.mjs', '--only', 'wasm'], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] });
if (withPython) execFileSync('node', ['scripts/setup.mjs', '--only', 'python'], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] });
await init({ module_or_path: readFileSync(new URL('../solver-wasm/pkg/brio_wasm_bg.wasm', import.meta.url)) });
const native = buildNative();
if (withLively) ensureLively();

const PASSES = 3;
const round = (v, d = 3) => (v === null || Number.isNaN(v) ? null : Number(v.toFixed(d)));
const sameTrajectory = (a, b) => JSON.stringify(a) === JSON.stringify(b);
const BEFORE = 'cold, as before issue 15 (no warm-up, a new State per solve)';
const sets = { cold: [], [BEFORE]: [], warm: [], python: [] };
const emit = (set, out) => {
  sets[set].push(out);
  if (json) console.log(JSON.stringify({ set, ...out }));
};
const loadStart = loadavg()[0];
for (const row of [...buildScenarios(wasm, only), ...(await studioScenarios(wasm, only))]) {
  const id = { robot: row.robot, scenario: row.scenario };
  log(`${row.robot} ${row.scenario}: wasm…`);
  runWasm(wasm, row); // warm the JIT once
  const passes = Array.from({ length: PASSES }, () => runWasm(wasm, row));
  const w = passes[0];
  if (passes.some((p) => !sameTrajectory(p.positions, w.positions))) throw new Error(`${row.robot} ${row.scenario}: passes differ (not deterministic)`);
  // The solver is deterministic, so every pass does the same work per frame; the per-frame
  // minimum over the passes drops what other processes (2 shared cores) and GC pauses add.
  const quiet = w.timesMs.map((_, i) => Math.min(...passes.map((p) => p.timesMs[i])));
  const warmMedian = quantile(w.timesMs, 0.5);
  log('  native…');
  const n = runNative(native, row);
  const l = withLively && row.lively !== false ? (log('  lively-tk…'), runLively(row)) : null;
  const livelyMedian = l ? quantile(l.timesMs, 0.5) : null;
  const baseline = { lively_median_ms: round(livelyMedian) };
  for (const before of withCold ? [false, ...(flag('--compare-before') ? [true] : [])] : []) {
    log(`  cold × ${processes}${before ? ' (as before)' : ''}…`);
    const c = runCold(row, { processes, before });
    if (!sameTrajectory(c.positions, w.positions)) throw new Error(`${row.robot} ${row.scenario}: the cold trajectory differs from the warm one`);
    emit(before ? BEFORE : 'cold', {
      ...id,
      ...coldColumns(c, warmMedian, round),
      ...baseline,
      ratio: l ? round(livelyMedian / quantile(c.first, 0.5), 1) : null,
    });
  }
  const c = clearance(w.minBoxDistance);
  const lc = l ? clearance(l.minBoxDistance) : null;
  emit('warm', {
    ...id,
    brio_wasm_median_ms: round(warmMedian),
    brio_wasm_p99_ms: round(quantile(quiet, 0.99)),
    brio_wasm_p99_single_pass_ms: round(quantile(w.timesMs, 0.99)),
    brio_native_median_ms: round(quantile(n.timesMs, 0.5)),
    ...baseline,
    ratio: l ? round(livelyMedian / warmMedian, 1) : null,
    pos_err_mm: round(trackingErrorMm(row.frames, w.positions), 2),
    lively_pos_err_mm: l ? round(trackingErrorMm(row.frames, l.positions), 2) : null,
    penetrations: row.config.shapes.length ? c.penetrations : null,
    min_clearance_mm: row.config.shapes.length && c.minClearance !== null ? round(c.minClearance * 1000, 1) : null,
    lively_penetrations: row.config.shapes.length && lc ? lc.penetrations : null,
    frames: row.frames.length,
    frames_at_cap: w.iterations.filter((i) => i >= (row.config.options?.maxIterations ?? 100)).length,
  });
  if (withPython && row.arm) emit('python', pythonRow(row, w, n, l, livelyMedian));
}

/** brio from Python against lively-tk from Python (`l`, same row, same run); brio's overhead over
 * native from the medians of per-frame minima over three passes each (native: `n` and two more).
 * The Python extension computes with the wasm build's math functions (brio-py/build.rs), so its
 * trajectory must equal the wasm one (`w`) to the last bit; the native example uses the system's. */
function pythonRow(row, w, n, l, livelyMedian) {
  log('  brio from Python…');
  const p = runBrioPython(row);
  if (!sameTrajectory(p.positions, w.positions)) throw new Error(`${row.robot} ${row.scenario}: brio from Python and from wasm differ`);
  const natives = [n, runNative(native, row), runNative(native, row)];
  const nativeQuiet = n.timesMs.map((_, i) => Math.min(...natives.map((r) => r.timesMs[i])));
  const pyMedian = quantile(p.timesMs, 0.5);
  return {
    robot: row.robot,
    scenario: row.scenario,
    brio_py_median_ms: round(pyMedian),
    brio_py_p99_ms: round(quantile(p.quietMs, 0.99)),
    brio_py_quiet_median_ms: round(quantile(p.quietMs, 0.5), 4),
    brio_native_quiet_median_ms: round(quantile(nativeQuiet, 0.5), 4),
    py_overhead_us: round((quantile(p.quietMs, 0.5) - quantile(nativeQuiet, 0.5)) * 1000, 1),
    lively_py_median_ms: round(livelyMedian),
    ratio: l ? round(livelyMedian / pyMedian, 1) : null,
    pos_err_mm: round(trackingErrorMm(row.frames, p.positions), 2),
    lively_pos_err_mm: l ? round(trackingErrorMm(row.frames, l.positions), 2) : null,
  };
}

if (!json) {
  console.log(
    `${new Date().toISOString().slice(0, 10)} · ${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length} · Node ${process.version} · load ${loadStart.toFixed(1)} → ${loadavg()[0].toFixed(1)}`,
  );
  for (const [set, rows] of Object.entries(sets)) if (rows.length) printTable(set, rows);
}
