// The large-program mode of the studio bench: compile time (Node, the app's own compile), load to
// first robot with the program autosaved, and the main-thread cost of adding a state and undoing.
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';
import { bigProgram } from './bigProgram.mjs';
import { tracedMainThread } from './mainThread.mjs';
import { observe } from './scenarios.mjs';

/** The middle value of `xs` (the upper one of an even count). */
export const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

/**
 * The app's own compile of `program`, timed in Node (medians of `runs`): of a program never compiled
 * before (fresh objects each run: what opening it costs), and again after an edit of one state
 * (compiling keeps each untouched state's part).
 */
export async function compileMs(root, program, runs = 7) {
  const { runnerImport } = await import('vite');
  const { module } = await runnerImport(pathToFileURL(join(root, 'src', 'program', 'compile.ts')).href, { configFile: false, logLevel: 'error' });
  const time = (p) => {
    const t0 = performance.now();
    module.compileProgram(p, { robotHasCollision: true });
    return performance.now() - t0;
  };
  const fresh = [];
  const edited = [];
  for (let i = 0; i < runs; i++) {
    const p = structuredClone(program);
    fresh.push(time(p));
    const states = [...p.states];
    states[1] = { ...states[1], name: `${states[1].name} (edited)` };
    edited.push(time({ ...p, states }));
  }
  return { compile_ms: Number(median(fresh).toFixed(1)), recompile_after_edit_ms: Number(median(edited).toFixed(1)) };
}

/**
 * Clicks the button labelled `label` inside the page: ms of the click itself (React renders after it,
 * in a microtask), until the next frame is painted, long tasks, and the main thread's time over the
 * second after it (`traced`, from a trace: every task, of it the commit waiting for software WebGL's
 * draw of the robot view and garbage collection), which `lessIdle` turns into the click's work.
 */
async function clickCost(page, label) {
  let inPage;
  const traced = await tracedMainThread(page, async () => {
    inPage = await page.evaluate(async (name) => {
      const el = document.querySelector(`button[aria-label="${name}"]`);
      const t0 = performance.now();
      el.click();
      const t1 = performance.now();
      await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
      const t2 = performance.now();
      await new Promise((r) => setTimeout(r, 1000 - (t2 - t0)));
      const long = window.__bench.longTasks.filter((l) => l.start >= t0 - 1 && l.start <= t0 + 1000);
      return {
        sync_ms: Number((t1 - t0).toFixed(1)),
        to_paint_ms: Number((t2 - t0).toFixed(1)),
        long_task_ms: Math.round(long.reduce((s, l) => s + l.ms, 0)),
        long_tasks: long.length,
      };
    }, label);
  });
  return { ...inPage, traced };
}

/** How many more times the fitted page adds a state and undoes, after its first add and undo. */
export const AGAIN = 6;

/** The main thread's time over one second of the page left alone. */
const idleSecond = (page) => tracedMainThread(page, () => page.waitForTimeout(1000));

/**
 * Each click's work: its second's main-thread time less the median of the page's idle seconds taken
 * between the clicks (`work_ms`, `gpu_wait_ms`, `gc_ms`). One idle second varies by ±20 ms (the
 * status bar, the worker's frames, the plots, a collection now and then); the median of many does not.
 */
function lessIdle(idles) {
  const base = Object.fromEntries(['busy_ms', 'gpu_wait_ms', 'gc_ms'].map((k) => [k, median(idles.map((i) => i[k]))]));
  const work = ({ traced, ...click }) => ({
    ...click,
    work_ms: traced.busy_ms - base.busy_ms,
    gpu_wait_ms: traced.gpu_wait_ms - base.gpu_wait_ms,
    gc_ms: traced.gc_ms - base.gc_ms,
  });
  return { base, pair: ({ add_state, undo }) => ({ add_state: work(add_state), undo: work(undo) }) };
}

export function programFixture(root) {
  return bigProgram(root);
}

/** Adding a state, then undoing it, each after a second left alone (pushed to `idles`). */
async function addThenUndo(page, idles) {
  idles.push(await idleSecond(page));
  const add = await clickCost(page, 'State block');
  await page.waitForTimeout(1000); // the autosave of the edit, and a frame or two
  idles.push(await idleSecond(page));
  const undo = await clickCost(page, 'Undo');
  await page.waitForTimeout(1000);
  return { add_state: add, undo };
}

/** Each figure's median over `samples`, and the work's mean (which carries the major GCs that the edits bring on now and then). */
function typical(samples) {
  const out = Object.fromEntries(Object.keys(samples[0]).map((k) => [k, median(samples.map((x) => x[k]))]));
  return { ...out, work_mean_ms: Math.round(samples.reduce((sum, x) => sum + x.work_ms, 0) / samples.length) };
}

/**
 * One fresh page with the large program autosaved: load, playback, then adding a state and undoing
 * as the program opens (fitted: the whole canvas at 20 %, rows drawn as bars; the page's first add
 * and undo, then `AGAIN` more: their medians, and the mean of their work) and at 100 % (zoomed in
 * on the middle: text drawn, most states off screen).
 */
export async function runProgramMode(page, url, program) {
  await page.addInitScript(
    (text) => {
      if (!sessionStorage.getItem('bench-seeded')) localStorage.setItem('brio.autosave', text);
      sessionStorage.setItem('bench-seeded', '1');
    },
    JSON.stringify({ program, docName: null }),
  );
  await page.goto(url);
  // A build that cannot play the program (the one before issue 14's fixes refused 2 000 objectives) never draws it.
  const drawn = await page.evaluate(() => window.__benchFirstDrawn);
  const load_ms = drawn === null ? 'not drawn in 60 s' : Math.round(drawn);
  const playing = await observe(page, 3);
  const idles = [];
  const first = await addThenUndo(page, idles);
  const more = [];
  for (let i = 0; i < AGAIN; i++) more.push(await addThenUndo(page, idles)); // the same edits, their code run before (compiled, optimised)
  const fitted = lessIdle(idles);
  const again = more.map(fitted.pair);
  for (let i = 0; i < 9; i++) await page.getByRole('button', { name: 'Zoom In' }).click(); // 0.2 · 1.2⁹ ≈ 1
  await page.waitForTimeout(1500);
  const zoomIdles = [];
  const zoomedClicks = await addThenUndo(page, zoomIdles);
  const zoomed = lessIdle(zoomIdles).pair(zoomedClicks);
  return {
    fitted: { load_ms, ...playing, idle_busy_ms: fitted.base.busy_ms, ...fitted.pair(first) },
    again: { add_state: typical(again.map((a) => a.add_state)), undo: typical(again.map((a) => a.undo)) },
    zoomed,
  };
}
