// The digest of the wasm package's Rust sources (every .rs, .toml and .lock under solver-wasm/ but
// the build output and the Python extension's crate). The wasm build stamps the package with it (`solver-wasm/pkg/.source-hash`), so the
// set-up rebuilds only after a change and tests/solverTypes.test.ts can tell a stale package.
import { createHash } from 'node:crypto';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';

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

/** `root`: the project folder. */
export function solverSourceDigest(root) {
  const hash = createHash('sha256');
  // The Python extension's crate is not part of the wasm build.
  for (const f of sourceFiles(join(root, 'solver-wasm'), ['brio-py'])) hash.update(f).update(readFileSync(f));
  return hash.digest('hex');
}

/** Where the wasm build writes the digest of the sources it was built from. */
export const SOURCE_STAMP = join('solver-wasm', 'pkg', '.source-hash');
