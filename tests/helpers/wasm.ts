// Loads the real wasm build (solver-wasm/pkg) in Node for tests; no mocks.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import init, * as wasm from '../../solver-wasm/pkg/brio_wasm.js';
import type { WasmApi } from '../../src/solver/types';

const root = new URL('../../', import.meta.url);
let loaded: Promise<WasmApi> | null = null;

export function loadWasm(): Promise<WasmApi> {
  loaded ??= init({ module_or_path: readFileSync(new URL('solver-wasm/pkg/brio_wasm_bg.wasm', root)) }).then((): WasmApi => wasm);
  return loaded;
}

export function readRobotFile(path: string): string {
  return readFileSync(fileURLToPath(new URL(`robots/${path}`, root)), 'utf8');
}
