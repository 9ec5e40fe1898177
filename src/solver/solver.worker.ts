/// <reference lib="webworker" />
// The only file that imports the wasm package. It wires messages to `handleMessage`.
import init, * as wasm from '../../solver-wasm/pkg/brio_wasm.js';
import { createHandler, type WasmApi } from './handleMessage';
import type { FromSolver, ToSolver } from './protocol';

declare const self: DedicatedWorkerGlobalScope;
const post = (msg: FromSolver) => self.postMessage(msg);

const ready = init().then(() => {
  const handler = createHandler(wasm as unknown as WasmApi);
  post(handler.ready());
  return handler;
});

ready.catch((e: unknown) => {
  post({ type: 'failed', id: -1, error: { kind: 'workerLost', message: `the solver failed to load: ${String(e)}` } });
});

self.onmessage = async (ev: MessageEvent<ToSolver>) => {
  const handler = await ready;
  handler.handle(ev.data, post);
};
