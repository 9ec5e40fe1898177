// A small import-graph reader for the layer test: every relative import of every .ts/.tsx file
// under a folder (static, type-only, re-exports, dynamic `import()` and Vite's
// `new URL('./x.ts', import.meta.url)` worker form), resolved to files, plus the file cycles.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, posix, relative, sep } from 'node:path';

/** Source files with their resolved relative imports, paths relative to the root given. */
export type ImportGraph = Map<string, string[]>;

const SOURCE = /\.tsx?$/;
const RESOLVE_SUFFIXES = ['', '.ts', '.tsx', '/index.ts', '/index.tsx'];

function listSources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return listSources(path);
    return SOURCE.test(name) ? [path] : [];
  });
}

/** The source text with comments blanked out (strings and template literals kept as they are). */
export function stripComments(text: string): string {
  let out = '';
  let i = 0;
  while (i < text.length) {
    const c = text[i];
    const next = text[i + 1];
    if (c === '/' && next === '/') {
      while (i < text.length && text[i] !== '\n') i++;
    } else if (c === '/' && next === '*') {
      const end = text.indexOf('*/', i + 2);
      i = end < 0 ? text.length : end + 2;
      out += ' ';
    } else if (c === "'" || c === '"' || c === '`') {
      const start = i++;
      while (i < text.length && text[i] !== c) i += text[i] === '\\' ? 2 : 1;
      out += text.slice(start, ++i);
    } else {
      out += c;
      i++;
    }
  }
  return out;
}

const IMPORT_FORMS = [
  /\bfrom\s*(['"])([^'"]+)\1/g, // import … from '…', export … from '…'
  /\bimport\s*(['"])([^'"]+)\1/g, // import '…' (side effects)
  /\bimport\s*\(\s*(['"])([^'"]+)\1\s*\)/g, // import('…')
  /\bnew\s+URL\s*\(\s*(['"])([^'"]+)\1\s*,\s*import\.meta\.url/g, // Vite's worker and asset form
];

/** Every module specifier a source text names. */
export function importSpecifiers(text: string): string[] {
  const code = stripComments(text);
  return IMPORT_FORMS.flatMap((form) => [...code.matchAll(form)].map((m) => m[2]));
}

/** The file a relative specifier names inside `root`, or null for a package, a file outside the
 * sources or a non-code file (stylesheet, JSON); a missing .ts file throws. */
function resolveRelative(root: string, fromFile: string, specifier: string): string | null {
  if (!specifier.startsWith('.')) return null;
  const base = join(dirname(join(root, fromFile)), specifier);
  if (toKey(root, base).startsWith('..')) return null;
  for (const suffix of RESOLVE_SUFFIXES) {
    const candidate = base + suffix;
    if (SOURCE.test(candidate) && existsSync(candidate) && statSync(candidate).isFile()) return toKey(root, candidate);
  }
  if (/\.[a-z]+$/.test(specifier) && !SOURCE.test(specifier)) return null;
  throw new Error(`${fromFile}: cannot resolve import '${specifier}'`);
}

const toKey = (root: string, path: string) => relative(root, path).split(sep).join(posix.sep);

/** The graph of every source file under `root`. */
export function readImportGraph(root: string): ImportGraph {
  const graph: ImportGraph = new Map();
  for (const path of listSources(root).sort()) {
    const file = toKey(root, path);
    const targets = importSpecifiers(readFileSync(path, 'utf8')).map((s) => resolveRelative(root, file, s));
    graph.set(file, [...new Set(targets.filter((t) => t !== null))].sort());
  }
  return graph;
}

/** Strongly connected components of more than one file (or a file importing itself): the cycles. */
export function fileCycles(graph: ImportGraph): string[][] {
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const cycles: string[][] = [];
  let counter = 0;
  const visit = (file: string) => {
    index.set(file, counter);
    low.set(file, counter++);
    stack.push(file);
    onStack.add(file);
    for (const target of graph.get(file) ?? []) {
      if (!index.has(target)) {
        visit(target);
        low.set(file, Math.min(low.get(file)!, low.get(target)!));
      } else if (onStack.has(target)) low.set(file, Math.min(low.get(file)!, index.get(target)!));
    }
    if (low.get(file) !== index.get(file)) return;
    const component: string[] = [];
    let member: string;
    do {
      member = stack.pop()!;
      onStack.delete(member);
      component.push(member);
    } while (member !== file);
    if (component.length > 1 || (graph.get(file) ?? []).includes(file)) cycles.push(component.sort());
  };
  for (const file of graph.keys()) if (!index.has(file)) visit(file);
  return cycles;
}

/** One layer of the documented order: folders (`store/`) and root files (`main.tsx`) under the root. */
export type Layer = string[];

/** The numbered list under `## Layers` in ARCHITECTURE.md, lowest first: each item's backticked names before its dash. */
export function readLayers(markdown: string): Layer[] {
  const section = markdown.split(/^## /m).find((s) => s.startsWith('Layers'));
  if (!section) throw new Error('ARCHITECTURE.md has no "## Layers" section');
  return section
    .split('\n')
    .map((line) => /^\d+\.\s+(.*?)\s+—/.exec(line)?.[1])
    .filter((head) => head !== undefined)
    .map((head) => [...head.matchAll(/`([^`]+)`/g)].map((m) => m[1]));
}

/** Where a file belongs: the most specific listed folder containing it (or the file itself, for a root file), and that entry's layer. */
export function placeOf(layers: Layer[], file: string): { unit: string; layer: number } | null {
  let best: { unit: string; layer: number } | null = null;
  layers.forEach((entries, layer) => {
    for (const entry of entries) {
      const contains = entry.endsWith('/') ? file.startsWith(entry) : file === entry;
      if (contains && (!best || entry.length > best.unit.length)) best = { unit: entry, layer };
    }
  });
  return best;
}

/** The cycles between units (folders of the layer list): the file cycles of the graph collapsed onto them. */
export function unitCycles(graph: ImportGraph, unitOf: (file: string) => string): string[][] {
  const units: ImportGraph = new Map();
  for (const [file, targets] of graph) {
    const from = unitOf(file);
    const edges = new Set([...(units.get(from) ?? []), ...targets.map(unitOf).filter((to) => to !== from)]);
    units.set(from, [...edges]);
  }
  return fileCycles(units);
}
