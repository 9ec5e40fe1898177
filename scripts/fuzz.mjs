#!/usr/bin/env node
// `npm run fuzz -- --count N [--seed S]`: the fuzz suite's long run. The JS targets (through the
// real wasm build and parseProgram) and the Rust property tests, N cases each; prints one line
// per target and exits 1 if any case broke the contract. `npm test` runs the same at 1 000 cases.
import { spawnSync } from 'node:child_process';
import { runnerImport } from 'vite';

const args = process.argv.slice(2);
const flag = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const v = Number(args[i + 1]);
  if (!Number.isInteger(v) || v < 1 || v > 10_000_000) {
    console.error(`fuzz: ${name} needs a whole number from 1 to 10000000, got "${args[i + 1] ?? ''}"`);
    process.exit(2);
  }
  return v;
};
const count = flag('--count', 1000);
const seed = flag('--seed', 20261215);

const { module } = await runnerImport(new URL('./fuzz/main.ts', import.meta.url).pathname, { configFile: false, logLevel: 'error' });
let failed = await module.runJsTargets(count, seed);

const started = Date.now();
const cargo = spawnSync('cargo', ['test', '-q', '-p', 'brio-core', '--test', 'fuzz'], {
  cwd: new URL('../solver-wasm', import.meta.url).pathname,
  env: { ...process.env, PROPTEST_CASES: String(count), PROPTEST_RNG_SEED: String(seed) },
  encoding: 'utf8',
});
const ok = cargo.status === 0;
console.log(
  `Rust proptest (URDF parsing, construction, solve): ${count} cases per target, ${ok ? 'all kept the contract' : 'FAILED'} in ${((Date.now() - started) / 1000).toFixed(1)} s`,
);
if (!ok) {
  console.log(cargo.stdout.slice(-4000), cargo.stderr.slice(-4000));
  failed = true;
}
process.exitCode = failed ? 1 : 0;
