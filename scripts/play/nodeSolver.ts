// The real wasm solver and the served robot files, in Node. The solver is warmed up once at load
// (`warmUp`, as in the studio's worker), so the run is fast from its first frame.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import init, * as wasm from '../../solver-wasm/pkg/brio_wasm.js';
import type { WasmApi } from '../../src/solver/types';

const root = new URL('../../', import.meta.url);
let loaded: Promise<WasmApi> | null = null;

export function loadSolverApi(): Promise<WasmApi> {
  loaded ??= init({ module_or_path: readFileSync(new URL('solver-wasm/pkg/brio_wasm_bg.wasm', root)) }).then((): WasmApi => {
    wasm.warmUp();
    return wasm;
  });
  return loaded;
}

/** Reads a file the studio serves at `url` (`/robots/<id>/…` comes from the installed robots folder). */
export function readServedFile(url: string): ArrayBuffer {
  if (!url.startsWith('/robots/')) throw new Error(`only installed robot files can be read headless, not ${url}`);
  const path = fileURLToPath(new URL(`.${decodeURI(url)}`, root));
  const bytes = readFileSync(path);
  return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
}
