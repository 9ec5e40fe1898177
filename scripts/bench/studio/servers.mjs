// The builds the studio bench compares: this checkout's `dist` (built if missing) and, optionally, the
// build of another commit (`--base <ref>`), extracted with `git archive` beside the checkout's
// node_modules, solver build and robots, built once into test-results/bench-base/<sha>/dist.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, rmSync, symlinkSync } from 'node:fs';
import { join } from 'node:path';

const sh = (cmd, args, cwd) => {
  const r = spawnSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  if (r.status !== 0) throw new Error(`\`${cmd} ${args.join(' ')}\` failed in ${cwd}`);
  return r.stdout.trim();
};

/** A folder holding a built studio: { name, root (its vite project) }. */
export function currentBuild(root, rebuild) {
  if (rebuild || !existsSync(join(root, 'dist', 'index.html'))) sh('node', ['node_modules/vite/bin/vite.js', 'build', '--logLevel', 'error'], root);
  return { name: 'this', root };
}

export function baseBuild(root, ref) {
  const sha = sh('git', ['rev-parse', '--verify', `${ref}^{commit}`], root);
  const dir = join(root, 'test-results', 'bench-base', sha.slice(0, 12));
  if (!existsSync(join(dir, 'dist', 'index.html'))) {
    rmSync(dir, { recursive: true, force: true });
    mkdirSync(dir, { recursive: true });
    const tar = spawnSync('sh', ['-c', `git archive ${sha} | tar -x -C "${dir}"`], { cwd: root, stdio: 'inherit' });
    if (tar.status !== 0) throw new Error(`could not extract ${ref}`);
    symlinkSync(join(root, 'node_modules'), join(dir, 'node_modules'));
    rmSync(join(dir, 'robots'), { recursive: true, force: true });
    symlinkSync(join(root, 'robots'), join(dir, 'robots'));
    mkdirSync(join(dir, 'solver-wasm'), { recursive: true });
    rmSync(join(dir, 'solver-wasm', 'pkg'), { recursive: true, force: true });
    symlinkSync(join(root, 'solver-wasm', 'pkg'), join(dir, 'solver-wasm', 'pkg'));
    sh('node', ['node_modules/vite/bin/vite.js', 'build', '--logLevel', 'error'], dir);
  }
  return { name: `${ref} (${sha.slice(0, 8)})`, root: dir };
}

/** Starts `vite preview` of a build on `port`; resolves with { url, stop } once it answers. */
export async function preview(build, port) {
  const child = spawn('node', ['node_modules/vite/bin/vite.js', 'preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'], {
    cwd: build.root,
    stdio: ['ignore', 'ignore', 'inherit'],
  });
  const url = `http://127.0.0.1:${port}`;
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(url)).ok) return { url, stop: () => child.kill() };
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  child.kill();
  throw new Error(`vite preview of ${build.name} did not answer on ${url}`);
}
