/// <reference lib="webworker" />
// The only file that imports the wasm package. It wires messages to `handleMessage`. The solving
// worker runs the package's warm-up (`warmUp`: every code path of a frame, on a test arm, so the
// engine optimises the solver early; issue 15, docs/benchmarks.md): a short part before it says
// `ready`, the rest in slices once the page has loaded (`warmUpInSlices`). The URDF inspector's
// worker skips it.
import init, * as wasm from '../../solver-wasm/pkg/brio_wasm.js';
import { createHandler } from './handleMessage';
import { INSPECTOR_WORKER_NAME, type FromSolver, type ToSolver } from './protocol';
import { WARM_UP_PLAN, warmUpInSlices } from './warmUpInSlices';

declare const self: DedicatedWorkerGlobalScope;
const post = (msg: FromSolver) => self.postMessage(msg);

const solving = self.name !== INSPECTOR_WORKER_NAME;
const ready = init().then(() => {
  if (solving) wasm.warmUp(WARM_UP_PLAN.first);
  // postMessage copies every frame at once, so the session may reuse one State (no garbage per frame).
  const handler = createHandler(wasm, undefined, { reuseState: true });
  post(handler.ready());
  if (solving) void warmUpInSlices((n) => wasm.warmUp(n));
  return handler;
});

ready.catch((e: unknown) => {
  post({ type: 'failed', id: -1, error: { kind: 'workerLost', message: `the solver failed to load: ${String(e)}` } });
});

self.onmessage = async (ev: MessageEvent<ToSolver>) => {
  const handler = await ready;
  handler.handle(ev.data, post);
};
