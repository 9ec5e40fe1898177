// Everything a fresh machine needs before `npm start` or `npm test`. Each step skips itself when done.
// usage: node scripts/setup.mjs [--with-browser] [--with-python] [--with-robot-link] [--only wasm|python]
//
// After the npm packages, three chains run side by side, each in its own process with its output in
// test-results/setup/<chain>.log (printed when it ends): the solver (wasm-bindgen CLI, then the wasm
// build), the Python package, and the downloads (robot data, Chromium, the stand-in robot's venv).
// The two Rust builds end in a long single-threaded link (LTO), so together they keep both cores
// busy; the downloads wait on the network, not the cores. On a fresh machine this saves minutes.
import { spawn } from 'node:child_process';
import { mkdirSync, openSync, readFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { pythonPackage } from './lib/python.mjs';
import { robotLinkVenv } from './lib/robotLink.mjs';
import { installRobots } from './lib/robots.mjs';
import { step } from './lib/run.mjs';
import { chromium, npmPackages, rustComponents, wasmBindgenCli, wasmBuild, wasmTarget } from './lib/toolchain.mjs';

export const root = join(dirname(fileURLToPath(import.meta.url)), '..');
process.env.PATH = `${join(process.env.HOME ?? '', '.cargo', 'bin')}:${process.env.PATH}`;

const PYTHON_STEP = 'Python package brio → .venv (pip install ./python)';
const WASM_STEP = 'solver → wasm (release build + wasm-bindgen glue)';

/** The steps of one chain, run in order in this process. */
const chains = {
  wasm: async () => {
    await step('wasm-bindgen CLI', wasmBindgenCli);
    await step(WASM_STEP, () => wasmBuild(root));
  },
  python: () => step(PYTHON_STEP, () => pythonPackage(root)),
  assets: async ({ withBrowser, withRobotLink }) => {
    await step('robot data (pinned registry packages)', () => installRobots(root));
    if (withBrowser) await step('Chromium for end-to-end tests', chromium);
    if (withRobotLink) await step('stand-in robot for the robot-link tests (Python venv, Foxglove SDK)', () => robotLinkVenv(root));
  },
};

/** Runs chain `name` in a child process; resolves with its exit code once its log is printed. */
function inBackground(name, flags) {
  const dir = join(root, 'test-results', 'setup');
  mkdirSync(dir, { recursive: true });
  const log = join(dir, `${name}.log`);
  const fd = openSync(log, 'w');
  const child = spawn(process.execPath, [fileURLToPath(import.meta.url), '--chain', name, ...flags], { stdio: ['ignore', fd, fd] });
  return new Promise((resolve) => {
    const report = (code) => {
      process.stdout.write(`\n── ${name} (${relative(root, log)}) ──\n${readFileSync(log, 'utf8')}`);
      resolve(code ?? 1);
    };
    child.on('exit', report);
    child.on('error', (e) => (console.error(`could not start the ${name} set-up: ${e.message}`), resolve(1)));
  });
}

/** The npm packages and the Rust toolchain's parts: what every other step, and cargo, needs first. */
export async function setupToolchain() {
  await step('npm packages', () => npmPackages(root));
  await step('Rust wasm32 target', wasmTarget);
  await step('rustfmt and clippy', rustComponents);
}

/** The solver, Python and download chains side by side (after `setupToolchain`). */
export async function setupChains({ withBrowser = false, withPython = false, withRobotLink = false } = {}) {
  const flags = [withBrowser && '--with-browser', withRobotLink && '--with-robot-link'].filter(Boolean);
  const names = ['wasm', ...(withPython ? ['python'] : []), 'assets'];
  console.log(`\n▶ side by side: ${names.join(', ')} (each log printed when it ends)`);
  const codes = await Promise.all(names.map((n) => inBackground(n, flags)));
  const failed = names.filter((_, i) => codes[i] !== 0);
  if (failed.length > 0) {
    console.error(`✗ set-up failed in: ${failed.join(', ')} (see the ✗ line in its log above)`);
    process.exit(1);
  }
}

export async function setup({ only = null, ...opts } = {}) {
  if (only === 'wasm') return step(WASM_STEP, () => wasmBuild(root));
  if (only === 'python') return step(PYTHON_STEP, () => pythonPackage(root));
  await setupToolchain();
  await setupChains(opts);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const flags = { withBrowser: args.includes('--with-browser'), withPython: args.includes('--with-python'), withRobotLink: args.includes('--with-robot-link') };
  const chainAt = args.indexOf('--chain');
  const onlyAt = args.indexOf('--only');
  if (chainAt >= 0) await chains[args[chainAt + 1]](flags);
  else await setup({ ...flags, only: onlyAt >= 0 ? args[onlyAt + 1] : null });
}
