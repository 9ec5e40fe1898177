// The page's main-thread time over one action, from a Chrome trace: every task the renderer's main
// thread ran (ms), of that the time it waited for the GPU process (with software WebGL the
// compositor's commit waits for each 3D frame to be drawn on the CPU; on a GPU that wait is ~0), and
// the time it spent collecting garbage (a major GC lands in whichever second reaches the heap's limit).
const CATEGORIES = ['toplevel', 'devtools.timeline', 'gpu'];

function mainThreadTime(events) {
  const names = new Map(events.filter((e) => e.name === 'thread_name').map((e) => [`${e.pid}:${e.tid}`, e.args.name]));
  const byThread = new Map();
  for (const e of events) {
    if (e.ph !== 'X' || !e.dur || names.get(`${e.pid}:${e.tid}`) !== 'CrRendererMain') continue;
    const key = `${e.pid}:${e.tid}`;
    byThread.set(key, [...(byThread.get(key) ?? []), e]);
  }
  // the page's renderer: the main thread that ran the most
  const busiest = [...byThread.values()].map((list) => {
    const tasks = list.filter((e) => e.name === 'ThreadControllerImpl::RunTask').sort((a, b) => a.ts - b.ts);
    let [busy, end] = [0, -Infinity];
    for (const t of tasks) {
      if (t.ts >= end) busy += t.dur; // nested tasks (a nested run loop) are inside their parent's time
      end = Math.max(end, t.ts + t.dur);
    }
    const gpuWait = list.filter((e) => e.name === 'CommandBufferProxyImpl::WaitForGetOffset').reduce((s, e) => s + e.dur, 0);
    return { busy, gpuWait, gc: spanned(list.filter((e) => GC_EVENT.test(e.name))) };
  });
  const top = busiest.sort((a, b) => b.busy - a.busy)[0] ?? { busy: 0, gpuWait: 0, gc: 0 };
  return { busy_ms: Math.round(top.busy / 1000), gpu_wait_ms: Math.round(top.gpuWait / 1000), gc_ms: Math.round(top.gc / 1000) };
}

/** The main thread's garbage collection: scavenges, mark-compacts, and the incremental marking and sweeping steps between. */
const GC_EVENT = /^(MajorGC|MinorGC|V8\.GC_MC_INCREMENTAL(_START)?|V8\.GC_MC_SWEEP)$/;

/** The time covered by `events` (overlapping ones counted once), in µs. */
function spanned(events) {
  let [total, end] = [0, -Infinity];
  for (const e of [...events].sort((a, b) => a.ts - b.ts)) {
    total += Math.max(0, e.ts + e.dur - Math.max(e.ts, end));
    end = Math.max(end, e.ts + e.dur);
  }
  return total;
}

/** Runs `action` (resolving when its window is over) under a trace; the main thread's time meanwhile. */
export async function tracedMainThread(page, action) {
  const browser = page.context().browser();
  await browser.startTracing(page, { categories: CATEGORIES });
  await action();
  const trace = JSON.parse((await browser.stopTracing()).toString('utf8'));
  return mainThreadTime(trace.traceEvents ?? trace);
}
