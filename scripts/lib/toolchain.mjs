// Toolchain set-up steps: npm packages, the wasm32 target, wasm-bindgen-cli, Chromium, the wasm build.
import { createHash } from 'node:crypto';
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { probe, run, StepError } from './run.mjs';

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

/** The Rust sources, manifests and lock files under `dir`, except the folders named in `skip`. */
export function sourceFiles(dir, skip = []) {
  const out = [];
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (name === 'target' || name === 'pkg' || skip.includes(name)) continue;
    if (statSync(p).isDirectory()) out.push(...sourceFiles(p, skip));
    else if (/\.(rs|toml|lock)$/.test(name)) out.push(p);
  }
  return out;
}

/** Release build of the solver to wasm32 plus the wasm-bindgen glue, skipped if sources are unchanged. */
export function wasmBuild(root) {
  const ws = join(root, 'solver-wasm');
  const pkg = join(ws, 'pkg');
  const hash = createHash('sha256');
  // The Python extension's crate is not part of the wasm build.
  for (const f of sourceFiles(ws, ['brio-py'])) hash.update(f).update(readFileSync(f));
  const digest = hash.digest('hex');
  const stamp = join(pkg, '.source-hash');
  if (existsSync(stamp) && readFileSync(stamp, 'utf8') === digest && existsSync(join(pkg, 'brio_wasm_bg.wasm'))) {
    return 'up to date';
  }
  run('cargo', ['build', '--release', '--target', 'wasm32-unknown-unknown', '-p', 'brio-wasm'], { cwd: ws });
  const wasm = join(ws, 'target', 'wasm32-unknown-unknown', 'release', 'brio_wasm.wasm');
  run('wasm-bindgen', ['--target', 'web', '--out-dir', pkg, wasm]);
  writeFileSync(stamp, digest);
  return `built ${(statSync(join(pkg, 'brio_wasm_bg.wasm')).size / 1024).toFixed(0)} KB`;
}
