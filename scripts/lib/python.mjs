// The Python package `brio` (python/, its extension built from solver-wasm/crates/brio-py) in the
// project venv `.venv/` (git-ignored), for the pytest suite, the examples and `npm run bench`.
// Installed with `pip install ./python`, the same command a user runs, skipped when no input
// changed (hash of the Python and Rust sources it is built from, the pins and the interpreter).
import { createHash } from 'node:crypto';
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { probe, run, StepError } from './run.mjs';
import { sourceFiles } from './solverSources.mjs';

export const venvDir = (root) => join(root, '.venv');
export const venvPython = (root) => join(venvDir(root), 'bin', 'python');

/** Every file under `dir` (the Python package: sources, stubs, py.typed). */
function allFiles(dir) {
  const out = [];
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (name === '__pycache__') continue;
    if (statSync(p).isDirectory()) out.push(...allFiles(p));
    else out.push(p);
  }
  return out;
}

function inputsHash(root, python) {
  const ws = join(root, 'solver-wasm');
  const files = [
    join(root, 'python', 'pyproject.toml'),
    join(root, 'python', 'requirements-dev.txt'),
    ...allFiles(join(root, 'python', 'brio')),
    join(ws, 'Cargo.toml'),
    join(ws, 'Cargo.lock'),
    ...['brio-core', 'brio-bindings', 'brio-py'].flatMap((c) => sourceFiles(join(ws, 'crates', c))),
  ];
  const hash = createHash('sha256').update(probe(python, ['--version']) ?? '');
  for (const f of files) hash.update(relative(root, f)).update(readFileSync(f));
  return hash.digest('hex');
}

function createVenv(root) {
  if (existsSync(venvPython(root))) return;
  const r = run('python3', ['-m', 'venv', venvDir(root)], { allowFailure: true, capture: true });
  if (r.status !== 0) {
    throw new StepError(`python3 -m venv failed (on Debian/Ubuntu: apt-get install python3-venv):\n${(r.stderr || r.stdout).trim()}`);
  }
}

/** Builds and installs `brio` into `.venv/` with the pinned build and test tools, unless up to date. */
export function pythonPackage(root) {
  if (probe('python3', ['--version']) === null) throw new StepError('python3 is not available: install Python 3.10 or newer');
  createVenv(root);
  const python = venvPython(root);
  const stamp = join(venvDir(root), '.brio-inputs-hash');
  const digest = inputsHash(root, python);
  if (existsSync(stamp) && readFileSync(stamp, 'utf8') === digest) return 'up to date';
  // The venv's bin first on PATH, as in an activated venv: the maturin backend runs `maturin`.
  // Its own Cargo target folder: the wasm build runs beside it during set-up, and two builds in one
  // folder would wait on each other's lock.
  const env = {
    ...process.env,
    PATH: `${join(venvDir(root), 'bin')}:${process.env.PATH}`,
    VIRTUAL_ENV: venvDir(root),
    CARGO_TARGET_DIR: join(root, 'solver-wasm', 'target', 'python'),
  };
  const pip = (args) => run(python, ['-m', 'pip', '--disable-pip-version-check', 'install', '-q', ...args], { cwd: root, env });
  pip(['-r', join('python', 'requirements-dev.txt')]);
  // The build tools are in the venv already: no isolated build environment to fetch them again.
  console.log('  building the extension (release profile; a few minutes the first time)');
  pip(['--no-build-isolation', '--no-deps', '--force-reinstall', './python']);
  writeFileSync(stamp, digest);
  return `installed brio ${probe(python, ['-c', 'import brio; print(brio.__version__)'])} into .venv`;
}
