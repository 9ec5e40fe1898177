// The first minute of a new user, run against both servers: the production preview and the dev server
// that `npm start` serves (project "dev", playwright.config.ts). Page loads, the default robot and its
// example appear, a program plays, an event fires; no page error or console error on the way (./test).
import { expect, test } from './test';
import { PlaybackPage } from './pages/PlaybackPage';
import { StudioPage } from './pages/StudioPage';

test('smoke: the studio loads with the Panda, plays an example and takes an event', async ({ page }, info) => {
  const studio = new StudioPage(page);
  const pb = new PlaybackPage(page);
  await studio.open();
  await expect(page.locator('#root')).not.toBeEmpty();
  await studio.waitForMeshes();
  await expect(studio.status()).toContainText('Franka Panda');
  await expect(studio.status()).toHaveAttribute('data-mesh-failures', '0');
  await studio.waitForFrames(5);
  expect(await studio.canvasCoverage()).toBeGreaterThan(0.05);
  // a first visit opens the welcome example on the default robot, undo has nothing to take back
  await expect(pb.canvas().getByRole('group', { name: 'State Above pick' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();

  await pb.openExample('Kiosk (Pepper)');
  await expect(studio.status()).toContainText('Pepper', { timeout: 30_000 });
  await expect(pb.canvas().getByRole('group', { name: 'State Idle' })).toBeVisible();
  await pb.button('Play').click();
  await expect(pb.mode()).toHaveText('playing');
  await expect(pb.activeStateNode()).toHaveAttribute('aria-label', 'State Idle', { timeout: 20_000 });
  await pb.waitForMoreFrames(10);
  await pb
    .events()
    .getByRole('button', { name: /person approaches/ })
    .click();
  await expect(pb.activeStateNode()).toHaveAttribute('aria-label', 'State Greeting');
  await page.screenshot({ path: `test-results/screenshots/smoke-${info.project.name}.png` });
});
