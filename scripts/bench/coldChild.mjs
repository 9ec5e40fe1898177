#!/usr/bin/env node
// One cold row in a fresh Node process, as a worker or the headless runner starts: load the wasm
// package, run its warm-up (`warmUp()`, unless `--no-warm-up`), build the row's solver and time every
// frame from the first. Prints one JSON object: load and warm-up times, per-frame times, positions.
// `node scripts/bench/coldChild.mjs <row.json> [--no-warm-up]` (the row file is written by bench.mjs).
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';

const [file, ...flags] = process.argv.slice(2);
const t0 = performance.now();
const wasm = await import('../../solver-wasm/pkg/brio_wasm.js');
await wasm.default({ module_or_path: readFileSync(new URL('../../solver-wasm/pkg/brio_wasm_bg.wasm', import.meta.url)) });
const t1 = performance.now();
if (!flags.includes('--no-warm-up')) wasm.warmUp();
const t2 = performance.now();
const row = JSON.parse(readFileSync(file, 'utf8'));
const { runWasm } = await import('./wasmRunner.mjs');
const run = runWasm(wasm, row);
process.stdout.write(JSON.stringify({ loadMs: t1 - t0, warmUpMs: t2 - t1, ...run }));
