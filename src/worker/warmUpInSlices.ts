// The solving worker's warm-up (issue 15: `warmUp`, every code path of a frame on a test arm, so V8
// optimises the solver early). Run whole before `ready` (1500 frames), it took ~700 ms of a core
// while the page was loading the studio and the robot: on two cores that delayed the first robot
// drawn by ~175 ms. Now a short part runs before `ready` (every function compiled once, so no real
// frame pays for compiling, and a few hot ones optimised) and the rest in slices once the page has
// loaded: until then frames are up to ~2.5× slower than warm (a Panda frame ~0.2 ms, far inside
// its 16.7 ms), and the loop keeps its pace: a slice is a few ms, between ticks.

export type WarmUpPlan = { first: number; delayMs: number; frames: number; framesPerSlice: number; gapMs: number };

/**
 * The package's default warm-up, 1500 frames: 200 before `ready` (the scenario's first 200 take
 * every path: escapes at 80–99, shapes added at 45 and deleted at 90, weight changes), then 1300 in
 * slices of 10 (~3 ms, a fifth of a 60 Hz tick; each repeats the scenario's first frames, the
 * common path) every 20 ms from 2 s after that.
 */
export const WARM_UP_PLAN: WarmUpPlan = { first: 200, delayMs: 2000, frames: 1300, framesPerSlice: 10, gapMs: 20 };

/** Runs the slices of `plan` after its `first` part (the caller's, before `ready`); resolves with the frames run once done. */
export function warmUpInSlices(
  warmUp: (frames: number) => unknown,
  plan: WarmUpPlan = WARM_UP_PLAN,
  wait: (ms: number) => Promise<void> = (ms) => new Promise((r) => setTimeout(r, ms)),
): Promise<number> {
  const slice = async (done: number): Promise<number> => {
    if (done >= plan.frames) return done;
    const n = Math.min(plan.framesPerSlice, plan.frames - done);
    warmUp(n);
    await wait(plan.gapMs);
    return slice(done + n);
  };
  return wait(plan.delayMs).then(() => slice(0));
}
