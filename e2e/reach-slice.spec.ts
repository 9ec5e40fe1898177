// The thin slice end to end: real wasm solver in the worker, real Panda meshes, real Chromium.
import { expect, test } from './test';
import { StudioPage } from './pages/StudioPage';

test('the Panda is solved in the worker every frame, and moves when a program plays', async ({ page }) => {
  const meshErrors: string[] = [];
  page.on('console', (m) => {
    if (/mesh failed/i.test(m.text())) meshErrors.push(m.text());
  });
  const studio = new StudioPage(page);
  await studio.open();
  await studio.waitForMeshes();
  await expect(studio.status()).toHaveAttribute('data-mesh-failures', '0');
  await expect(studio.status()).toContainText('meshes: 11/11');

  await studio.waitForFrames(10); // the worker's loop previews the new program's state
  await page.getByRole('button', { name: 'File ▾' }).click();
  await page.getByRole('menuitem', { name: 'Example: Cobot keyframes (Panda)' }).click();
  await expect(page.getByRole('region', { name: 'State machine' }).getByText('Above pick')).toBeVisible();
  await page.getByRole('toolbar', { name: 'Playback controls' }).getByRole('button', { name: 'Play' }).click();
  const before = await studio.jointValues();
  await page.waitForTimeout(1500);
  const after = await studio.jointValues();
  expect(before).toHaveLength(8); // 7 arm joints + 1 finger (the other finger mimics it)
  const moved = before.map((v, i) => Math.abs(v - after[i])).reduce((a, b) => Math.max(a, b), 0);
  expect(moved).toBeGreaterThan(0.01);

  await expect(page.getByRole('region', { name: 'State machine' }).getByText('Power On')).toBeVisible();
  expect(await studio.canvasCoverage()).toBeGreaterThan(0.05);
  expect(meshErrors).toEqual([]);
  await page.screenshot({ path: 'test-results/screenshots/reach-slice.png' });
});

test('a broken URDF is reported in words, not a blank screen', async ({ page }) => {
  await page.route('**/robots/panda/urdf/panda_collision.urdf', (route) =>
    route.fulfill({ status: 200, contentType: 'application/xml', body: '<robot name="broken"><link name="a">' }),
  );
  const studio = new StudioPage(page);
  await studio.open();
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('The robot description could not be read');
  await expect(alert).toHaveAttribute('data-kind', 'invalidUrdf');
  // no robot, so nothing to play: said as such, not "loading"
  await expect(page.getByTestId('playback-mode')).toHaveText('not playable');
  await expect(page.getByRole('status', { name: 'Solver status' })).toContainText('no robot: it could not be loaded');
  await page.screenshot({ path: 'test-results/screenshots/broken-urdf.png' });
});
