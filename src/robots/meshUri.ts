// Where a mesh named in a URDF lives. Presets: `package://<prefix>` → the served robot folder, and
// anything else relative to the URDF (also pybullet-style `package://meshes/…`, which means the
// `meshes` folder beside the URDF). User files: the loaded file whose path shares the longest tail
// with the URI.

export type MeshResolver = (uri: string) => string;

/** Resolves `path` against a base URL path such as `/robots/ur5/urdf/ur5.urdf` (no origin needed). */
export function relativeTo(basePath: string, path: string): string {
  if (path.startsWith('/')) return path;
  const base = basePath.split('/').slice(0, -1);
  for (const part of path.split('/')) {
    if (part === '..') base.pop();
    else if (part !== '.' && part !== '') base.push(part);
  }
  return base.join('/') || '/';
}

/** A resolver for a served URDF: known `package://` prefixes map to folders, the rest is relative. */
export function servedResolver(urdfPath: string, prefixes: Record<string, string>): MeshResolver {
  const keys = Object.keys(prefixes)
    .filter(Boolean)
    .sort((a, b) => b.length - a.length);
  return (uri) => {
    const key = keys.find((k) => uri.startsWith(k));
    if (key) return prefixes[key] + uri.slice(key.length);
    if (/^[a-z]+:\/\//i.test(uri) && !uri.startsWith('package://')) return uri; // http(s), blob, data
    return relativeTo(urdfPath, uri.replace(/^package:\/\//, ''));
  };
}

function segments(path: string): string[] {
  return path
    .replace(/^[a-z]+:\/\//i, '')
    .split(/[\\/]+/)
    .filter((s) => s && s !== '.');
}

/**
 * A resolver over loaded files (`path → URL`, paths as in the folder or zip). Each URI goes to the
 * file sharing the longest run of trailing path segments (at least the file name); unmatched URIs
 * resolve to `missing:<uri>` so the mesh loader reports them by name.
 */
export function fileSetResolver(files: Map<string, string>): MeshResolver {
  const entries = [...files].map(([path, url]) => ({ parts: segments(path).map((s) => s.toLowerCase()), url }));
  return (uri) => {
    if (/^(https?|blob|data):/i.test(uri)) return uri;
    const want = segments(uri).map((s) => s.toLowerCase());
    let best: { url: string; score: number } | null = null;
    for (const e of entries) {
      let score = 0;
      while (score < want.length && score < e.parts.length && want[want.length - 1 - score] === e.parts[e.parts.length - 1 - score]) score++;
      if (score > 0 && (!best || score > best.score)) best = { url: e.url, score };
    }
    return best ? best.url : `missing:${uri}`;
  };
}
