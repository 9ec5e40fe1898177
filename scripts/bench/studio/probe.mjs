// In-page instruments of the studio bench, installed before the app's own scripts (addInitScript):
// long tasks, long animation frames (their script part and their rendering part), animation frames, and "robot drawn" = the robot named, its meshes settled and a solved
// frame shown after that (the next animation frame after a new solver frame).
export function installProbe() {
  const w = window;
  w.__bench = { longTasks: [], longFrames: [], rafs: [] };
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.__bench.longTasks.push({ start: e.startTime, ms: e.duration });
    }).observe({ type: 'longtask', buffered: true });
    // a frame over 50 ms: until styleAndLayoutStart its tasks and rAF callbacks, after it style, layout, paint, commit
    new PerformanceObserver((list) => {
      for (const e of list.getEntries())
        w.__bench.longFrames.push({
          start: e.startTime,
          ms: e.duration,
          renderMs: e.startTime + e.duration - (e.styleAndLayoutStart || e.startTime + e.duration),
        });
    }).observe({ type: 'long-animation-frame', buffered: true });
  } catch {
    /* no long-task or long-frame timing in this browser */
  }
  const tick = (t) => {
    w.__bench.rafs.push(t);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  const frames = () => w.__brio?.live.getState().frame ?? -1;
  /** Resolves with performance.now() when robot `id` is drawn with a frame solved after that; null after `timeoutMs`. */
  w.__benchRobotDrawn = (id, timeoutMs = 60_000) =>
    new Promise((resolve) => {
      const deadline = performance.now() + timeoutMs;
      let seen = null; // the solver frame counter when the meshes settled
      const poll = () => {
        const o = document.querySelector('[data-testid="robot-overlay"]');
        const d = o?.dataset;
        const settled = d && d.robot === id && d.loading === 'false' && d.meshesDone === 'true';
        if (performance.now() > deadline) return resolve(null); // never drawn: the row says so
        if (!settled) seen = null;
        else if (seen === null) seen = frames();
        else if (frames() > seen) return resolve(performance.now());
        requestAnimationFrame(poll);
      };
      poll();
    });
  w.__benchFirstDrawn = w.__benchRobotDrawn('panda');
}

/** Playback metrics of the window [t0, t1] (performance.now() times), run in the page. */
export function windowStats([t0, t1, frames0, frames1]) {
  const b = window.__bench;
  const long = b.longTasks.filter((l) => l.start >= t0 && l.start <= t1);
  const rafs = b.rafs.filter((t) => t >= t0 && t <= t1).length;
  const secs = (t1 - t0) / 1000;
  return {
    long_tasks: long.length,
    long_task_max_ms: long.length ? Math.round(Math.max(...long.map((l) => l.ms))) : 0,
    render_fps: Number((rafs / secs).toFixed(1)),
    worker_fps: Number(((frames1 - frames0) / secs).toFixed(1)),
  };
}
