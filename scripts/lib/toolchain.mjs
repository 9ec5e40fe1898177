// Toolchain set-up steps: npm packages, the wasm32 target, rustfmt and clippy, wasm-bindgen-cli,
// Chromium, the wasm build.
import { existsSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { probe, run, StepError } from './run.mjs';
import { SOURCE_STAMP, solverSourceDigest } from './solverSources.mjs';

export const WASM_BINDGEN_VERSION = '0.2.130';

export function npmPackages(root) {
  const marker = join(root, 'node_modules', '.package-lock.json');
  const lock = join(root, 'package-lock.json');
  if (existsSync(marker) && statSync(marker).mtimeMs >= statSync(lock).mtimeMs) return 'up to date';
  run('npm', ['ci', '--no-audit', '--no-fund'], { cwd: root, env: { ...process.env, PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' } });
  return 'installed';
}

export function wasmTarget() {
  const installed = probe('rustup', ['target', 'list', '--installed']);
  if (installed === null) throw new StepError('rustup is not available: install Rust with rustup first');
  if (installed.split('\n').includes('wasm32-unknown-unknown')) return 'present';
  run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
  return 'added';
}

/** rustfmt and clippy for the static gates (scripts/lib/gates.mjs); a minimal Rust profile lacks them. */
export function rustComponents() {
  const installed = probe('rustup', ['component', 'list', '--installed']);
  if (installed === null) throw new StepError('rustup is not available: install Rust with rustup first');
  const missing = ['rustfmt', 'clippy'].filter((c) => !installed.split('\n').some((line) => line.startsWith(`${c}-`)));
  if (missing.length === 0) return 'present';
  run('rustup', ['component', 'add', ...missing]);
  return `added ${missing.join(', ')}`;
}

export function wasmBindgenCli() {
  const current = probe('wasm-bindgen', ['--version']);
  if (current === `wasm-bindgen ${WASM_BINDGEN_VERSION}`) return current;
  console.log(`  found ${current ?? 'none'}; installing wasm-bindgen-cli ${WASM_BINDGEN_VERSION} (about 3 minutes, once)`);
  run('cargo', ['install', 'wasm-bindgen-cli', '--version', WASM_BINDGEN_VERSION, '--no-default-features', '--bin', 'wasm-bindgen', '--force']);
  return `installed ${WASM_BINDGEN_VERSION}`;
}

export function chromium() {
  if (existsSync('/usr/bin/chromium')) return 'present';
  const sudo = process.getuid?.() === 0 ? [] : ['sudo'];
  const apt = (args) => (sudo.length ? run('sudo', ['apt-get', ...args]) : run('apt-get', args));
  apt(['update', '-q']);
  process.env.DEBIAN_FRONTEND = 'noninteractive';
  apt(['install', '-y', '-q', 'chromium']);
  return 'installed from Debian packages';
}

/** Release build of the solver to wasm32 plus the wasm-bindgen glue, skipped if sources are unchanged. */
export function wasmBuild(root) {
  const ws = join(root, 'solver-wasm');
  const pkg = join(ws, 'pkg');
  const digest = solverSourceDigest(root);
  const stamp = join(root, SOURCE_STAMP);
  if (existsSync(stamp) && readFileSync(stamp, 'utf8') === digest && existsSync(join(pkg, 'brio_wasm_bg.wasm'))) {
    return 'up to date';
  }
  // Its own Cargo target folder: set-up and `npm test` build the Python package, clippy and the
  // tests beside it, and builds sharing a folder wait on each other's lock.
  const target = join(ws, 'target', 'wasm');
  run('cargo', ['build', '--release', '--target', 'wasm32-unknown-unknown', '-p', 'brio-wasm'], { cwd: ws, env: { ...process.env, CARGO_TARGET_DIR: target } });
  const wasm = join(target, 'wasm32-unknown-unknown', 'release', 'brio_wasm.wasm');
  run('wasm-bindgen', ['--target', 'web', '--out-dir', pkg, wasm]);
  writeFileSync(stamp, digest);
  return `built ${(statSync(join(pkg, 'brio_wasm_bg.wasm')).size / 1024).toFixed(0)} KB`;
}
