// Issue 9, point 9: small screens and long names. At 1024×700 nothing scrolls sideways and the
// simulator and canvas keep usable sizes; a long name is cut with an ellipsis on its node, in the
// inspector's heading and in the Problems list, the whole text in the title.
import { expect, test } from './test';
import { EditorPage } from './pages/EditorPage';

test.use({ viewport: { width: 1024, height: 700 } });

const LONG = 'Greet the visitor who just walked up to the kiosk and wave both arms for a while';

test('at 1024×700 nothing scrolls sideways and the simulator and canvas keep usable sizes', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.open();
  await editor.fileMenu('Example: Kiosk (Pepper)');
  await expect(editor.state('Idle')).toBeVisible();
  const widths = await page.evaluate(() => ({
    doc: document.documentElement.scrollWidth,
    body: document.body.scrollWidth,
    view: document.documentElement.clientWidth,
    topBar: [document.querySelector('.top-bar')!.scrollWidth, document.querySelector('.top-bar')!.clientWidth],
    status: [document.querySelector('.status-bar')!.scrollWidth, document.querySelector('.status-bar')!.clientWidth],
  }));
  expect(widths.doc).toBeLessThanOrEqual(widths.view);
  expect(widths.body).toBeLessThanOrEqual(widths.view);
  expect(widths.topBar[0], 'top bar content fits').toBeLessThanOrEqual(widths.topBar[1]);
  expect(await page.evaluate(() => window.scrollX)).toBe(0);
  await page.mouse.wheel(400, 0);
  expect(await page.evaluate(() => document.scrollingElement!.scrollLeft)).toBe(0);

  const sim = (await page.getByRole('region', { name: 'Robot simulator' }).boundingBox())!;
  const canvas = (await editor.canvas().boundingBox())!;
  expect(sim.width).toBeGreaterThanOrEqual(260);
  expect(sim.height).toBeGreaterThanOrEqual(240);
  expect(canvas.width).toBeGreaterThanOrEqual(300);
  expect(canvas.height).toBeGreaterThanOrEqual(500);
  // every top-bar control on screen
  for (const b of await page.locator('.top-bar button, .top-bar input, .top-bar select').all()) {
    const box = await b.boundingBox();
    if (box) expect(box.x + box.width, (await b.getAttribute('aria-label')) ?? (await b.textContent()) ?? '').toBeLessThanOrEqual(1024);
  }
  await page.screenshot({ path: 'test-results/screenshots/small-1024.png' });
});

test('a long state name is cut with an ellipsis on the node, the inspector heading and in Problems, whole in the title', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.open();
  await editor.fileMenu('Example: Kiosk (Pepper)');
  await expect(editor.state('Greeting')).toBeVisible();
  // a state nothing leads to (a Problems entry naming it), then the long name
  await editor
    .canvas()
    .locator('.react-flow__pane')
    .click({ position: { x: 20, y: 20 } });
  await editor.block('State').click();
  await editor.renameState('State', LONG);

  const cut = (el: Element) => {
    const s = getComputedStyle(el);
    return {
      overflowing: el.scrollWidth > el.clientWidth || el.scrollHeight > el.clientHeight,
      ellipsis: s.textOverflow === 'ellipsis' || s.webkitLineClamp !== 'none',
      title: el.closest('[title]')?.getAttribute('title'),
      width: el.getBoundingClientRect().width,
    };
  };
  const onNode = await editor.state(LONG).locator('.state-name').evaluate(cut);
  expect(onNode).toMatchObject({ overflowing: true, ellipsis: true, title: LONG });
  const node = (await editor.state(LONG).boundingBox())!;
  expect(node.width / (await editor.zoom())).toBeLessThanOrEqual(290);

  await editor.state(LONG).click();
  const heading = editor.inspector().getByRole('heading', { level: 2 });
  await expect(heading).toHaveAttribute('title', LONG);
  expect(await heading.evaluate(cut)).toMatchObject({ overflowing: true, ellipsis: true });

  const problems = editor.inspector().getByRole('region', { name: 'Problems' });
  const entry = problems.getByRole('button', { name: new RegExp(LONG.slice(0, 30)) }).first();
  await expect(entry).toBeVisible();
  const title = await entry.getAttribute('title');
  expect(title).toContain(LONG);
  const text = await entry.locator('.issue-text').evaluate(cut);
  expect(text).toMatchObject({ overflowing: true, ellipsis: true });
  const [entryBox, panelBox] = [(await entry.boundingBox())!, (await problems.boundingBox())!];
  expect(entryBox.x + entryBox.width).toBeLessThanOrEqual(panelBox.x + panelBox.width + 0.5);
  await page.screenshot({ path: 'test-results/screenshots/small-long-name.png' });
});
