// Every program edit goes through the action layer (src/store/programActions.ts and
// documentActions.ts): outside src/store/ no file calls the program store's edit methods or its
// setState. Reading the program (a selector, `getState().program`) is free.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { stripComments } from './helpers/importGraph';

const src = fileURLToPath(new URL('../src/', import.meta.url));

/** The function-typed members of the `ProgramStore` type: the store's edit methods. */
function storeMethods(): string[] {
  const text = readFileSync(join(src, 'store/programStore.ts'), 'utf8');
  const body = /export type ProgramStore = \{([\s\S]*?)\n\};/.exec(text)?.[1];
  if (!body) throw new Error('programStore.ts: no `export type ProgramStore = { … }`');
  return [...body.matchAll(/^\s+(\w+): \(/gm)].map((m) => m[1]);
}

/** Every place in `text` that edits the program store directly, as `line: code`. */
function directEdits(text: string, methods: string[]): string[] {
  const code = stripComments(text);
  const m = methods.join('|');
  const handles = [...code.matchAll(/\b(?:const|let)\s+(\w+)\s*=\s*useProgramStore\.getState\(\)\s*;/g)].map((h) => h[1]);
  const forms = [
    /\buseProgramStore\.setState\b/g,
    new RegExp(`\\buseProgramStore\\.getState\\(\\)\\.(?:${m})\\b`, 'g'),
    new RegExp(`\\buseProgramStore\\(\\s*\\(?(\\w+)\\)?\\s*=>\\s*\\1\\.(?:${m})\\b`, 'g'),
    ...handles.map((h) => new RegExp(`\\b${h}\\.(?:${m})\\b`, 'g')),
  ];
  return forms.flatMap((form) => [...code.matchAll(form)].map((hit) => `${code.slice(0, hit.index).split('\n').length}: ${hit[0]}`));
}

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sources(path);
    return /\.tsx?$/.test(name) && !/\.test\.tsx?$/.test(name) ? [path] : [];
  });
}

describe('the action layer', () => {
  const methods = storeMethods();

  it('knows the store’s edit methods', () => {
    expect(methods).toEqual(expect.arrayContaining(['apply', 'replace', 'restore', 'undo', 'redo', 'setName', 'setRobot', 'beginGesture', 'commitGesture']));
  });

  it('flags every direct form of an edit, and not a read', () => {
    const text = [
      'const a = useProgramStore.getState().apply(next);',
      'useProgramStore.setState({ past: [] });',
      'const setRobot = useProgramStore((s) => s.setRobot);',
      'const store = useProgramStore.getState();',
      'store.undo();',
      'const program = useProgramStore.getState().program;',
      'const name = useProgramStore((s) => s.program.name);',
      '// useProgramStore.getState().redo()',
    ].join('\n');
    expect(directEdits(text, methods)).toEqual([
      '2: useProgramStore.setState',
      '1: useProgramStore.getState().apply',
      '3: useProgramStore((s) => s.setRobot',
      '5: store.undo',
    ]);
  });

  it('is the only way the UI edits the program', () => {
    const offenders = sources(src)
      .filter((path) => !relative(src, path).startsWith('store/'))
      .flatMap((path) => directEdits(readFileSync(path, 'utf8'), methods).map((hit) => `${relative(src, path)}:${hit}`));
    expect(offenders, 'route these through src/store/programActions.ts or documentActions.ts').toEqual([]);
  });
});
