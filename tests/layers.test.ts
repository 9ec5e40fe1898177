// The folder graph of src/ has no upward arrows: no file imports a file of a higher layer (the
// order documented under "Layers" in ARCHITECTURE.md), no files import each other in a circle,
// and no folders do either.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { fileCycles, importSpecifiers, placeOf, readImportGraph, readLayers, unitCycles, type ImportGraph } from './helpers/importGraph';

const root = new URL('../', import.meta.url);
const src = fileURLToPath(new URL('src/', root));
const layers = readLayers(readFileSync(new URL('ARCHITECTURE.md', root), 'utf8'));
const graph = readImportGraph(src);

const place = (file: string) => {
  const found = placeOf(layers, file);
  if (!found) throw new Error(`${file} is in no layer of ARCHITECTURE.md's list`);
  return found;
};

describe('the import-graph reader', () => {
  it('finds every import form and none in comments', () => {
    const text = [
      "import { a } from './a';",
      "import type {\n  B,\n} from '../b';",
      "export * from './c';",
      "import './d.css';",
      "const e = lazy(() => import('./e'));",
      "new Worker(new URL('./f.worker.ts', import.meta.url), { type: 'module' });",
      "// import { g } from './g';",
      "/* export { h } from './h'; */",
      "const s = 'import nothing from here';",
    ].join('\n');
    expect(importSpecifiers(text).sort()).toEqual(['../b', './a', './c', './d.css', './e', './f.worker.ts']);
  });

  it('reports file cycles, self-imports and folder cycles', () => {
    const g: ImportGraph = new Map([
      ['a/x.ts', ['b/y.ts']],
      ['b/y.ts', ['a/x.ts']],
      ['c/z.ts', ['c/z.ts']],
      ['d/p.ts', ['e/q.ts']],
      ['e/q.ts', ['d/r.ts']],
      ['d/r.ts', []],
    ]);
    expect(fileCycles(g)).toEqual([['a/x.ts', 'b/y.ts'], ['c/z.ts']]);
    expect(unitCycles(g, (f) => f.split('/')[0]).map((c) => c.sort())).toEqual([
      ['a', 'b'],
      ['d', 'e'],
    ]);
  });

  it('reads the layer list and places files in the most specific folder', () => {
    expect(layers.length).toBeGreaterThan(4);
    expect(place('playback/runtime.ts')).not.toEqual(place('playback/ui/EventLog.tsx'));
    expect(place('playback/ui/EventLog.tsx').layer).toBeGreaterThan(place('playback/runtime.ts').layer);
    expect(place('main.tsx').unit).toBe('main.tsx');
  });

  it("sees the worker through Vite's `new URL(…, import.meta.url)` and lazy parts through `import()`", () => {
    expect(graph.get('worker/workerPool.ts')).toContain('worker/solver.worker.ts');
    expect(graph.get('app/lazyParts.tsx')).toContain('sim/Simulator.tsx');
  });
});

describe('the layers of src/', () => {
  it('place every source file', () => {
    const unplaced = [...graph.keys()].filter((file) => !placeOf(layers, file));
    expect(unplaced, 'add their folder to "## Layers" in ARCHITECTURE.md').toEqual([]);
  });

  it('have no file cycles', () => {
    expect(fileCycles(graph)).toEqual([]);
  });

  it('import only from the same or a lower layer', () => {
    const upward = [...graph].flatMap(([file, targets]) =>
      targets
        .filter((target) => place(target).layer > place(file).layer)
        .map((target) => `${file} (${place(file).unit}) imports ${target} (${place(target).unit}, a higher layer)`),
    );
    expect(upward).toEqual([]);
  });

  it('have no cycles between folders', () => {
    expect(unitCycles(graph, (file) => place(file).unit)).toEqual([]);
  });
});
