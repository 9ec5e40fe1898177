#!/usr/bin/env node
// One cold row in a fresh Node process, as the studio's worker starts: load the wasm package, run
// its warm-up (`warmUp()`), build the row's solver and time every frame from the first, each solve
// writing into the previous State (`solveInto`). `--before` does what the package did before issue
// 15: no warm-up, a new State object per solve. Prints one JSON object: load and warm-up times,
// per-frame times, positions. `node scripts/bench/coldChild.mjs <row.json> [--before]` (the row
// file is written by bench.mjs).
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';

const [file, ...flags] = process.argv.slice(2);
const t0 = performance.now();
const wasm = await import('../../solver-wasm/pkg/brio_wasm.js');
await wasm.default({ module_or_path: readFileSync(new URL('../../solver-wasm/pkg/brio_wasm_bg.wasm', import.meta.url)) });
const t1 = performance.now();
const before = flags.includes('--before');
if (!before) wasm.warmUp();
const t2 = performance.now();
const row = JSON.parse(readFileSync(file, 'utf8'));
const { runWasm } = await import('./wasmRunner.mjs');
const run = runWasm(wasm, row, { freshState: before });
process.stdout.write(JSON.stringify({ loadMs: t1 - t0, warmUpMs: t2 - t1, ...run }));
