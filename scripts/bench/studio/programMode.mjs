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
 * in a microtask), until the next frame is painted, and of main-thread work in the second after it:
 * long tasks, and every task (from a trace) less the same second measured idle just before
 * (`work_ms`; `gpu_wait_ms` of it the commit waiting for software WebGL's draw of the robot view,
 * `gc_ms` of it collecting garbage).
 */
async function clickCost(page, label, idle) {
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
  return { ...inPage, work_ms: traced.busy_ms - idle.busy_ms, gpu_wait_ms: traced.gpu_wait_ms - idle.gpu_wait_ms, gc_ms: traced.gc_ms - idle.gc_ms };
}

/** How many more times the fitted page adds a state and undoes, after its first add and undo. */
export const AGAIN = 6;

/** The main thread's time over one second of the page left alone. */
const idleSecond = (page) => tracedMainThread(page, () => page.waitForTimeout(1000));

export function programFixture(root) {
  return bigProgram(root);
}

/** Adding a state, then undoing it: the main-thread cost of each (after a second left alone). */
async function addThenUndo(page) {
  const add = await clickCost(page, 'State block', await idleSecond(page));
  await page.waitForTimeout(1000); // the autosave of the edit, and a frame or two
  const undo = await clickCost(page, 'Undo', await idleSecond(page));
  await page.waitForTimeout(1000);
  return { add_state: add, undo };
}

/** Each figure's median over `samples`, and the work's mean (which carries the major GCs that the edits bring on now and then). */
function typical(samples) {
  const out = Object.fromEntries(Object.keys(samples[0]).map((k) => [k, median(samples.map((x) => x[k]))]));
  return { ...out, work_mean_ms: Math.round(samples.reduce((sum, x) => sum + x.work_ms, 0) / samples.length) };
}

/** Adding a state and undoing, `times` over (each against one idle second): typical figures of an add and an undo whose code has run before. */
async function addThenUndoRepeated(page, times) {
  const idle = await idleSecond(page);
  const [adds, undos] = [[], []];
  for (let i = 0; i < times; i++) {
    adds.push(await clickCost(page, 'State block', idle));
    await page.waitForTimeout(1000);
    undos.push(await clickCost(page, 'Undo', idle));
    await page.waitForTimeout(1000);
  }
  return { add_state: typical(adds), undo: typical(undos) };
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
  const idle = await idleSecond(page);
  const fitted = await addThenUndo(page);
  const again = await addThenUndoRepeated(page, AGAIN); // the same edits, their code run before (compiled, optimised)
  for (let i = 0; i < 9; i++) await page.getByRole('button', { name: 'Zoom In' }).click(); // 0.2 · 1.2⁹ ≈ 1
  await page.waitForTimeout(1500);
  const zoomed = await addThenUndo(page);
  return { fitted: { load_ms, ...playing, idle_busy_ms: idle.busy_ms, ...fitted }, again, zoomed };
}
