// What the studio bench does in one fresh page: first load, every preset switch, and each example
// opened and played. Times are performance.now() differences measured inside the page.
import { windowStats } from './probe.mjs';

const PLAY_SECONDS = 4;

const since = (t0, t) => (t === null ? 'not drawn in 60 s' : Math.round(t - t0));

async function robotDrawnAfter(page, id, act) {
  const t0 = await page.evaluate(() => performance.now());
  const drawn = page.evaluate((rid) => window.__benchRobotDrawn(rid), id);
  await act();
  return since(t0, await drawn);
}

/** Metrics over `seconds` of whatever the page is doing now. */
export async function observe(page, seconds) {
  const start = await page.evaluate(() => [performance.now(), window.__brio.live.getState().frame]);
  await page.waitForTimeout(seconds * 1000);
  const end = await page.evaluate(() => [performance.now(), window.__brio.live.getState().frame]);
  return page.evaluate(windowStats, [start[0], end[0], start[1], end[1]]);
}

export async function firstLoad(page, url) {
  await page.goto(url);
  return since(0, await page.evaluate(() => window.__benchFirstDrawn));
}

/** From the press on the preset in the open Robot dialog (pressed inside the page, so the time is exact). */
export async function switchPreset(page, preset) {
  await page.getByRole('button', { name: /^Robot:/ }).click();
  const radio = page.getByRole('dialog', { name: 'Robot' }).getByRole('radio', { name: preset.name, exact: true });
  await radio.waitFor();
  const drawn = page.evaluate((rid) => window.__benchRobotDrawn(rid), preset.id);
  const t0 = await radio.evaluate((el) => {
    const t = performance.now();
    el.click();
    return t;
  });
  return since(t0, await drawn);
}

export async function playExample(page, example) {
  const load_ms = await robotDrawnAfter(page, example.robot, async () => {
    await page.getByRole('button', { name: 'File ▾' }).click();
    await page.getByRole('menuitem', { name: `Example: ${example.title}` }).click();
  });
  await page.getByRole('toolbar', { name: 'Playback controls' }).getByRole('button', { name: 'Play', exact: true }).click();
  const stats = await observe(page, PLAY_SECONDS);
  await page.getByRole('toolbar', { name: 'Playback controls' }).getByRole('button', { name: 'Stop', exact: true }).click();
  return { load_ms, ...stats };
}
