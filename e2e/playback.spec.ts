// Playback end to end in real Chromium: the real worker loop and wasm solver on the shipped examples.
import { expect, test } from './test';
import { PlaybackPage } from './pages/PlaybackPage';

test('Kiosk: play, fire "person approaches", the active state changes and the head turns', async ({ page }) => {
  const pb = new PlaybackPage(page);
  await pb.open();
  await pb.openExample('Kiosk (Pepper)');
  await expect(pb.status()).toContainText('Pepper', { timeout: 30_000 });
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
  await pb.waitForMoreFrames(5);

  await pb.button('Play').click();
  await expect(pb.mode()).toHaveText('playing');
  await expect(pb.events()).toContainText('Idle', { timeout: 20_000 });
  await expect(pb.activeStateNode()).toHaveAttribute('aria-label', 'State Idle');
  const fire = pb.events().getByRole('button', { name: /person approaches/ });
  await expect(fire).toBeVisible();
  await pb.waitForMoreFrames(20);
  const headBefore = await pb.jointValue('HeadYaw');
  await pb.screenshot('kiosk-idle');

  await fire.click();
  await expect(pb.activeStateNode()).toHaveAttribute('aria-label', 'State Greeting');
  await expect(pb.events()).toContainText('Greeting');
  await expect(pb.canvas().getByTestId('countdown-done-greeting')).toBeVisible(); // Greeting's 4 s timer counts down on its edge
  await expect(await pb.eventLog()).toContainText('"person approaches": Idle → Greeting');
  await expect.poll(async () => Math.abs((await pb.jointValue('HeadYaw')) - headBefore), { timeout: 20_000 }).toBeGreaterThan(0.1);
  await pb.screenshot('kiosk-greeting');

  await pb.button('Pause').click();
  await expect(pb.mode()).toHaveText('paused');
  await pb.button('Stop').click();
  await expect(pb.mode()).toHaveText('previewing');

  // Not playing, selecting a property previews its state; its joint goal shows as an arc on the joint.
  await pb
    .canvas()
    .getByRole('group', { name: 'State Greeting' })
    .getByRole('button', { name: /^Raise the right arm, Joint Match/ })
    .click();
  await expect.poll(async () => Math.abs((await pb.jointValue('RShoulderPitch')) - -1.2), { timeout: 30_000 }).toBeLessThan(0.1);
  await pb.screenshot('kiosk-joint-goal');
});

test('deleting the state a run is in stops the run and says why; another program opened while playing starts at rest', async ({ page }) => {
  const pb = new PlaybackPage(page);
  await pb.open();
  await pb.openExample('Kiosk (Pepper)');
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
  await pb.button('Play').click();
  await expect(pb.activeStateNode()).toHaveAttribute('aria-label', 'State Idle', { timeout: 20_000 });

  const idle = pb.canvas().getByRole('group', { name: 'State Idle' });
  await idle.getByText('Idle', { exact: true }).first().click();
  await page.getByRole('complementary', { name: 'Inspector' }).getByRole('button', { name: 'Delete state' }).click();
  await expect(pb.mode()).toHaveText('previewing');
  await expect(await pb.eventLog()).toContainText('run stopped: its state Idle is no longer in the program');
  await expect(page.getByTestId('playback-problem')).toHaveCount(0);
  const frames = await pb.solvedFrames();
  await expect.poll(() => pb.solvedFrames()).toBeGreaterThan(frames + 10); // the solver goes on, previewing
  await pb.screenshot('run-stopped-by-delete');

  await pb.button('Play').click();
  await expect(pb.mode()).toHaveText('playing');
  await page.getByRole('button', { name: 'File ▾' }).click();
  await page.getByRole('menuitem', { name: 'New' }).click();
  await expect(pb.mode()).toHaveText('previewing');
  await expect(pb.canvas().getByRole('group', { name: 'Power On Power On' })).toBeVisible();
  await expect(page.getByTestId('playback-problem')).toHaveCount(0);
  const now = await pb.solvedFrames();
  await expect.poll(() => pb.solvedFrames()).toBeGreaterThan(now + 10);
});

test('a solver worker that dies mid-run: the run ends, the page says so, a new worker takes over and plays again', async ({ page }) => {
  await page.addInitScript(() => {
    const Real = window.Worker;
    const made: Worker[] = [];
    (window as unknown as { __solveWorkers: Worker[] }).__solveWorkers = made;
    window.Worker = class extends Real {
      constructor(url: string | URL, options?: WorkerOptions) {
        super(url, options);
        if (options?.name === 'solver') made.push(this);
      }
    };
  });
  const pb = new PlaybackPage(page);
  await pb.open();
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
  await pb.button('Play').click();
  await expect(pb.activeStateNode()).toHaveCount(1, { timeout: 20_000 });
  // what a crash looks like from the page: the worker is gone and its error event fires
  await page.evaluate(() => {
    const w = (window as unknown as { __solveWorkers: Worker[] }).__solveWorkers[0];
    w.terminate();
    w.onerror?.(new ErrorEvent('error', { message: 'out of memory' }));
  });
  await expect(pb.mode()).toHaveText('previewing');
  await expect(page.getByTestId('playback-problem')).toHaveText('the run ended: the solver worker stopped: out of memory; a new solver took over');
  await expect(pb.activeStateNode()).toHaveCount(0);
  await expect(page.getByTestId('solver-error')).toHaveCount(0, { timeout: 20_000 }); // shown until the new worker runs the program
  const frames = await pb.solvedFrames();
  await expect.poll(() => pb.solvedFrames(), { timeout: 20_000 }).toBeGreaterThan(frames + 10);
  expect(await page.evaluate(() => (window as unknown as { __solveWorkers: Worker[] }).__solveWorkers.length)).toBe(2);

  await pb.button('Play').click();
  await expect(pb.mode()).toHaveText('playing');
  await expect(pb.activeStateNode()).toHaveCount(1, { timeout: 20_000 });
  await expect(page.getByTestId('playback-problem')).toHaveCount(0);
});
