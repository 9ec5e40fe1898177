// The boundary types are generated from the Rust types by the wasm build (tsify, see ARCHITECTURE.md)
// and never committed, so they can only go stale with the package itself: these tests fail when the
// package was built from other Rust sources than the checkout's, and when a function or method of
// the package reaches TypeScript untyped (`any`).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { SOURCE_STAMP, solverSourceDigest } from '../scripts/lib/solverSources.mjs';

const root = fileURLToPath(new URL('../', import.meta.url));
const declarations = () => readFileSync(`${root}solver-wasm/pkg/brio_wasm.d.ts`, 'utf8');

describe('the generated boundary types', () => {
  it('come from the Rust sources of this checkout', () => {
    const built = readFileSync(`${root}${SOURCE_STAMP}`, 'utf8');
    expect(built, 'solver-wasm/pkg is older than the Rust sources: run node scripts/setup.mjs --only wasm').toBe(solverSourceDigest(root));
  });

  it('type every function and method of the package (no any at the boundary)', () => {
    const api = declarations().split('export type InitInput')[0]; // the rest is wasm-bindgen's loader
    const untyped = api.split('\n').filter((line) => /\bany\b/.test(line) && !line.trim().startsWith('*'));
    expect(untyped).toEqual([]);
  });
});
