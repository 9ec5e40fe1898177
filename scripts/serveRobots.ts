// Vite plugin: serves the installed robot folders (robots/<id>/…) at /robots/<id>/… in dev and preview,
// with real 404s for missing files, and copies them into dist/robots at build time. Only files inside an
// installed robot folder are served; everything else under /robots/ (the committed catalog.json that
// the app imports as a module, with Vite's `?import` query) goes on to Vite.
import { cpSync, createReadStream, existsSync, readdirSync, statSync } from 'node:fs';
import { extname, join, relative, resolve, sep } from 'node:path';
import type { Connect, Plugin } from 'vite';

const TYPES: Record<string, string> = {
  '.urdf': 'application/xml',
  '.xml': 'application/xml',
  '.dae': 'model/vnd.collada+xml',
  '.stl': 'model/stl',
  '.obj': 'text/plain',
  '.mtl': 'text/plain',
  '.glb': 'model/gltf-binary',
  '.gltf': 'model/gltf+json',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.json': 'application/json',
  '.md': 'text/markdown',
};

/** What the middleware does with one request path: serve a file, answer an error, or pass it on. */
export type RobotRequest = { serve: string } | { status: 400 | 404; message: string } | 'next';

/** Decides a request for `rawUrl` against the robots folder `root` (absolute). Pure; tested. */
export function routeRobotRequest(root: string, rawUrl: string): RobotRequest {
  const [path, query = ''] = rawUrl.split('?');
  if (!path.startsWith('/robots/')) return 'next';
  if (query && /(^|&)(import|raw|url|worker|inline)(=|&|$)/.test(query)) return 'next'; // a Vite module request
  let rel: string;
  try {
    rel = decodeURIComponent(path.slice('/robots/'.length));
  } catch {
    return { status: 400, message: 'bad request: the path is not valid percent-encoding' };
  }
  if (rel.includes('\0')) return { status: 400, message: 'bad request: the path contains a NUL character' };
  const file = resolve(root, rel);
  const inside = relative(root, file);
  if (inside === '' || inside.startsWith('..') || inside.startsWith(sep) || !inside.includes(sep)) {
    // Outside the folder, the folder itself, or a top-level file (catalog.json, README.md): not a robot file.
    return inside.startsWith('..') ? { status: 404, message: `not found: ${path}` } : 'next';
  }
  const robotDir = join(root, inside.split(sep)[0]);
  if (!existsSync(robotDir) || !statSync(robotDir).isDirectory() || !existsSync(file) || !statSync(file).isFile()) {
    return { status: 404, message: `not found: ${path}` };
  }
  return { serve: file };
}

export function serveRobots(robotsDir: string): Plugin {
  const root = resolve(robotsDir);
  const middleware: Connect.NextHandleFunction = (req, res, next) => {
    const route = routeRobotRequest(root, req.url ?? '');
    if (route === 'next') return next();
    if ('status' in route) {
      res.statusCode = route.status;
      res.setHeader('Content-Type', 'text/plain; charset=utf-8');
      res.end(route.message);
      return;
    }
    res.setHeader('Content-Type', TYPES[extname(route.serve).toLowerCase()] ?? 'application/octet-stream');
    res.setHeader('Cache-Control', 'no-cache');
    const stream = createReadStream(route.serve);
    stream.on('error', () => {
      if (!res.headersSent) res.statusCode = 404;
      res.end();
    });
    stream.pipe(res);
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
