#!/usr/bin/env node
// `npm run bench [-- --json] [-- --only panda,collision-60] [-- --no-lively]`: times the solver per
// frame from JavaScript on the built wasm package (boundary included; median of one pass, p99 of
// the per-frame minimum over three passes and of one pass), natively, and the
// reference lively-tk 1.1.0 on the same URDF, objectives, targets and time stamps; prints a table.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { fileURLToPath } from 'node:url';
import init, * as wasm from '../solver-wasm/pkg/brio_wasm.js';
import { buildNative, ensureLively, runLively, runNative } from './bench/external.mjs';
import { buildScenarios } from './bench/scenarios.mjs';
import { studioScenarios } from './bench/studioScenarios.mjs';
import { clearance, quantile, trackingErrorMm } from './bench/stats.mjs';
import { runWasm } from './bench/wasmRunner.mjs';

const args = process.argv.slice(2);
const json = args.includes('--json');
const withLively = !args.includes('--no-lively');
const onlyAt = args.indexOf('--only');
const only = onlyAt >= 0 ? args[onlyAt + 1].split(',') : null;
const root = fileURLToPath(new URL('../', import.meta.url));
const log = (msg) => process.stderr.write(`${msg}\n`);

execFileSync('node', ['scripts/setup.mjs', '--only', 'wasm'], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] });
await init({ module_or_path: readFileSync(new URL('../solver-wasm/pkg/brio_wasm_bg.wasm', import.meta.url)) });
const native = buildNative();
if (withLively) ensureLively();

const PASSES = 3;
const round = (v, d = 3) => (v === null || Number.isNaN(v) ? null : Number(v.toFixed(d)));
const rows = [];
for (const row of [...buildScenarios(wasm, only), ...(await studioScenarios(wasm, only))]) {
  log(`${row.robot} ${row.scenario}: wasm…`);
  runWasm(wasm, row); // warm the JIT once
  const passes = Array.from({ length: PASSES }, () => runWasm(wasm, row));
  const w = passes[0];
  if (passes.some((p) => JSON.stringify(p.positions) !== JSON.stringify(w.positions))) throw new Error(`${row.robot} ${row.scenario}: passes differ (not deterministic)`);
  // The solver is deterministic, so every pass does the same work per frame; the per-frame
  // minimum over the passes drops what other processes (2 shared cores) and GC pauses add.
  const quiet = w.timesMs.map((_, i) => Math.min(...passes.map((p) => p.timesMs[i])));
  log('  native…');
  const n = runNative(native, row);
  const l = withLively && row.lively !== false ? (log('  lively-tk…'), runLively(row)) : null;
  const c = clearance(w.minBoxDistance);
  const lc = l ? clearance(l.minBoxDistance) : null;
  const out = {
    robot: row.robot,
    scenario: row.scenario,
    brio_wasm_median_ms: round(quantile(w.timesMs, 0.5)),
    brio_wasm_p99_ms: round(quantile(quiet, 0.99)),
    brio_wasm_p99_single_pass_ms: round(quantile(w.timesMs, 0.99)),
    brio_native_median_ms: round(quantile(n.timesMs, 0.5)),
    lively_median_ms: l ? round(quantile(l.timesMs, 0.5)) : null,
    ratio: l ? round(quantile(l.timesMs, 0.5) / quantile(w.timesMs, 0.5), 1) : null,
    pos_err_mm: round(trackingErrorMm(row.frames, w.positions), 2),
    lively_pos_err_mm: l ? round(trackingErrorMm(row.frames, l.positions), 2) : null,
    penetrations: row.config.shapes.length ? c.penetrations : null,
    min_clearance_mm: row.config.shapes.length && c.minClearance !== null ? round(c.minClearance * 1000, 1) : null,
    lively_penetrations: row.config.shapes.length && lc ? lc.penetrations : null,
    frames: row.frames.length,
    frames_at_cap: w.iterations.filter((i) => i >= (row.config.options?.maxIterations ?? 100)).length,
  };
  rows.push(out);
  if (json) console.log(JSON.stringify(out));
}

if (!json) {
  const cols = Object.keys(rows[0] ?? {});
  const cell = (v) => (v === null ? '–' : String(v));
  const widths = cols.map((c) => Math.max(c.length, ...rows.map((r) => cell(r[c]).length)));
  const line = (vals) => '| ' + vals.map((v, i) => v.padEnd(widths[i])).join(' | ') + ' |';
  console.log(`${new Date().toISOString().slice(0, 10)} · ${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length} · Node ${process.version}`);
  console.log(line(cols));
  console.log('|' + widths.map((w) => '-'.repeat(w + 2)).join('|') + '|');
  for (const r of rows) console.log(line(cols.map((c) => cell(r[c]))));
}
