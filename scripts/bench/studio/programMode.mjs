// The large-program mode of the studio bench: compile time (Node, the app's own compile), load to
// first robot with the program autosaved, and the main-thread cost of adding a state and undoing.
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';
import { bigProgram } from './bigProgram.mjs';
import { observe } from './scenarios.mjs';

export async function compileMs(root, program, runs = 7) {
  const { runnerImport } = await import('vite');
  const { module } = await runnerImport(pathToFileURL(join(root, 'src', 'program', 'compile.ts')).href, { configFile: false, logLevel: 'error' });
  const times = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    module.compileProgram(program, { robotHasCollision: true });
    times.push(performance.now() - t0);
  }
  return times.sort((a, b) => a - b)[runs >> 1];
}

/**
 * Clicks the button labelled `label` inside the page: ms of the click itself (React renders after it,
 * in a microtask), until the next frame is painted, and of main-thread work in the second after it:
 * long tasks, and of long animation frames their rendering part (style, layout, paint, commit; the
 * commit also waits for a WebGL draw of the robot view, which SwiftShader does on the CPU).
 */
const clickCost = (page, label) =>
  page.evaluate(async (name) => {
    const el = document.querySelector(`button[aria-label="${name}"]`);
    const t0 = performance.now();
    el.click();
    const t1 = performance.now();
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    const t2 = performance.now();
    await new Promise((r) => setTimeout(r, 1000));
    const within = (l) => l.start >= t0 - 1 && l.start <= t2 + 1000;
    const long = window.__bench.longTasks.filter(within);
    const frames = window.__bench.longFrames.filter(within);
    return {
      sync_ms: Number((t1 - t0).toFixed(1)),
      to_paint_ms: Number((t2 - t0).toFixed(1)),
      long_task_ms: Math.round(long.reduce((s, l) => s + l.ms, 0)),
      long_tasks: long.length,
      frame_render_ms: Math.round(frames.reduce((s, f) => s + f.renderMs, 0)),
    };
  }, label);

export function programFixture(root) {
  return bigProgram(root);
}

/** One fresh page with the large program autosaved. */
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
  const idle = await observe(page, 3);
  const add = await clickCost(page, 'State block');
  const undo = await clickCost(page, 'Undo');
  return { load_ms, ...idle, add_state: add, undo };
}
