// Vite plugin: serves the installed robot folders (robots/<id>/…) at /robots/… in dev and preview,
// with real 404s for missing files, and copies them into dist/robots at build time.
import { cpSync, createReadStream, existsSync, readdirSync, statSync } from 'node:fs';
import { extname, join, normalize, resolve } from 'node:path';
import type { Connect, Plugin } from 'vite';

const TYPES: Record<string, string> = {
  '.urdf': 'application/xml', '.xml': 'application/xml', '.dae': 'model/vnd.collada+xml', '.stl': 'model/stl',
  '.obj': 'text/plain', '.mtl': 'text/plain', '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json',
  '.png': 'image/png', '.jpg': 'image/jpeg', '.json': 'application/json', '.md': 'text/markdown',
};

export function serveRobots(robotsDir: string): Plugin {
  const root = resolve(robotsDir);
  const middleware: Connect.NextHandleFunction = (req, res, next) => {
    const url = decodeURIComponent((req.url ?? '').split('?')[0]);
    if (!url.startsWith('/robots/')) return next();
    const file = normalize(join(root, url.slice('/robots/'.length)));
    if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) {
      res.statusCode = 404;
      res.end(`not found: ${url}`);
      return;
    }
    res.setHeader('Content-Type', TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream');
    res.setHeader('Cache-Control', 'no-cache');
    createReadStream(file).pipe(res);
  };
  let outDir = 'dist';
  let isBuild = false;
  return {
    name: 'brio-serve-robots',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
      // Vitest also resolves this config (with a dummy outDir); copy only for a real `vite build`.
      isBuild = config.command === 'build' && !process.env.VITEST;
    },
    configureServer(server) {
      server.middlewares.use(middleware);
    },
    configurePreviewServer(server) {
      server.middlewares.use(middleware);
    },
    closeBundle() {
      if (!isBuild || !existsSync(root)) return;
      for (const entry of readdirSync(root)) {
        const from = join(root, entry);
        if (statSync(from).isDirectory()) cpSync(from, join(outDir, 'robots', entry), { recursive: true });
      }
    },
  };
}
