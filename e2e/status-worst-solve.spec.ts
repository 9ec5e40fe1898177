// The status bar shows the slowest solve of the last seconds beside the smoothed solve time, so a
// spike stays visible where it happened (issue 15).
import { expect, test } from './test';
import { StudioPage } from './pages/StudioPage';

test('the status bar shows the worst solve of the last 5 s', async ({ page }) => {
  const studio = new StudioPage(page);
  await studio.open();
  await studio.waitForFrames(10);
  const worst = studio.status().getByTestId('worst-solve');
  await expect(worst).toHaveText(/^worst \d+\.\d{2} ms$/);
  await expect(worst).toHaveAttribute('title', 'the slowest solve of the last 5 s');
});
