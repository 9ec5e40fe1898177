// The runners outside Node: the native example (cargo), lively-tk in a cached venv, and brio from
// Python in the project venv (.venv, built by `scripts/setup.mjs --only python`).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { homedir, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../../', import.meta.url));
const venv = join(homedir(), '.cache', 'brio', 'bench-venv');
const python = join(venv, 'bin', 'python');
const LIVELY = 'lively-tk==1.1.0';

export function buildNative() {
  execFileSync('cargo', ['build', '--release', '-q', '-p', 'brio-core', '--example', 'bench'], { cwd: join(root, 'solver-wasm'), stdio: 'inherit' });
  return join(root, 'solver-wasm', 'target', 'release', 'examples', 'bench');
}

/** Creates the venv and installs lively-tk into it once. */
export function ensureLively() {
  if (!existsSync(python)) {
    mkdirSync(join(homedir(), '.cache', 'brio'), { recursive: true });
    execFileSync('python3', ['-m', 'venv', venv], { stdio: 'inherit' });
  }
  try {
    execFileSync(python, ['-c', 'import lively'], { stdio: 'ignore' });
  } catch {
    execFileSync(python, ['-m', 'pip', 'install', '-q', LIVELY], { stdio: 'inherit' });
  }
}

export function scenarioFile(row) {
  const dir = join(tmpdir(), 'brio-bench');
  mkdirSync(dir, { recursive: true });
  const file = join(dir, `${row.robot}-${row.scenario}.json`);
  writeFileSync(file, JSON.stringify(row));
  return file;
}

const run = (cmd, args) => JSON.parse(execFileSync(cmd, args, { maxBuffer: 1 << 28, encoding: 'utf8' }));

export const runNative = (binary, row) => run(binary, [scenarioFile(row)]);
export const runLively = (row) => run(python, [join(root, 'scripts', 'bench', 'lively_runner.py'), scenarioFile(row)]);
export const runBrioPython = (row) => run(join(root, '.venv', 'bin', 'python'), [join(root, 'scripts', 'bench', 'brio_runner.py'), scenarioFile(row)]);
