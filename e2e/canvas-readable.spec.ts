// Issue 9, point 3: a canvas a designer can read. The examples open fitted with node text at least
// 11 px on screen at 1440×860, no two transition labels overlap (Idle ⇄ Greeting are bent apart) nor
// sit on a state, "Arrange" lays a program out automatically as one undoable edit, zoomed out below
// 40 % rows and transition labels draw without their text (names kept), and the minimap moves the
// view. Saves the canvases and the studio (the README's) as screenshots: into docs/ with
// BRIO_DOCS_SCREENSHOTS=1, else test-results/screenshots/.
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { expect, test } from './test';
import { boxesOverlap, EditorPage, type Box } from './pages/EditorPage';
import { StudioPage } from './pages/StudioPage';

test.use({ viewport: { width: 1440, height: 860 } });

const EXAMPLES = [
  { title: 'Kiosk (Pepper)', first: 'Idle', shot: 'kiosk-canvas' },
  { title: 'Cobot keyframes (Panda)', first: 'Above pick', shot: 'cobot-canvas' },
];
const shotPath = (name: string) => (process.env.BRIO_DOCS_SCREENSHOTS === '1' ? `docs/${name}.png` : `test-results/screenshots/${name}.png`);

/** The "Opened the … example." notice would sit on the canvas in a screenshot. */
async function dismissNotice(page: Page) {
  const dismiss = page.getByRole('button', { name: 'Dismiss notice' });
  // it also fades by itself after 4 s: either way it is gone
  await dismiss.click({ timeout: 2000 }).catch(() => undefined);
  await expect(dismiss).toBeHidden();
}

const overlapping = (boxes: Box[], others: Box[] = boxes) =>
  boxes.flatMap((a, i) => others.filter((b, j) => (boxes === others ? j > i : true) && boxesOverlap(a, b)).map((b) => `${a.name} ⟷ ${b.name}`));

for (const example of EXAMPLES) {
  test(`${example.title} opens fitted, node text ≥ 11 px, labels apart`, async ({ page }) => {
    const editor = new EditorPage(page);
    await editor.openExample(example.title, example.first);

    // every piece of text in a state, at its on-screen size
    const sizes = await editor
      .canvas()
      .locator('.state-node')
      .evaluateAll((nodes) => {
        const zoom = new DOMMatrixReadOnly(getComputedStyle(document.querySelector('.react-flow__viewport')!).transform).a;
        return nodes.flatMap((n) =>
          [...n.querySelectorAll('.state-name, .item-name, .group-name, .item-weight, .priority, .state-summary')].map((el) => ({
            text: el.textContent,
            px: parseFloat(getComputedStyle(el).fontSize) * zoom,
          })),
        );
      });
    expect(sizes.length).toBeGreaterThan(6);
    for (const s of sizes) expect(s.px, `“${s.text}” on screen`).toBeGreaterThanOrEqual(11);

    const { nodes, labels, pane } = await editor.boxes();
    // all of it in view
    for (const b of [...nodes, ...labels]) {
      expect(b.x, b.name).toBeGreaterThanOrEqual(pane.x);
      expect(b.y, b.name).toBeGreaterThanOrEqual(pane.y);
      expect(b.x + b.width, b.name).toBeLessThanOrEqual(pane.x + pane.width);
      expect(b.y + b.height, b.name).toBeLessThanOrEqual(pane.y + pane.height);
    }
    expect(labels.length).toBeGreaterThanOrEqual(4);
    expect(overlapping(labels), 'labels on labels').toEqual([]);
    expect(overlapping(labels, nodes), 'labels on states').toEqual([]);
    expect(overlapping(nodes), 'states on states').toEqual([]);
    await dismissNotice(page);
    await editor.canvas().screenshot({ path: shotPath(example.shot) });
  });
}

test('Arrange lays out a tangled program in one undoable step (button and Shift+L)', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.open();
  // the Kiosk with every state piled on one spot
  const kiosk = JSON.parse(readFileSync('public/examples/kiosk.brio.json', 'utf8'));
  kiosk.name = 'Piled up';
  kiosk.states = kiosk.states.map((s: { position: unknown }) => ({ ...s, position: { x: 100, y: 100 } }));
  await page
    .getByLabel('Import a program file')
    .setInputFiles({ name: 'piled.brio.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(kiosk)) });
  await expect(editor.state('Greeting')).toBeVisible();
  await editor.settle();
  expect(overlapping((await editor.boxes()).nodes).length).toBeGreaterThan(0);

  const arrange = editor.canvas().getByRole('button', { name: 'Arrange states' });
  await expect(arrange).toHaveAttribute('aria-keyshortcuts', 'Shift+L');
  await arrange.click();
  await editor.settle();
  const after = await editor.boxes();
  expect(overlapping(after.nodes)).toEqual([]);
  expect(overlapping(after.labels)).toEqual([]);
  const positions = (p: unknown) => (p as { states: { position: unknown }[] }).states.map((s) => s.position);
  await expect.poll(async () => new Set(positions(await editor.autosaved()).map((p) => JSON.stringify(p))).size).toBe(4);

  // one undo step back to the pile
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => new Set(positions(await editor.autosaved()).map((p) => JSON.stringify(p))).size).toBe(1);

  // the shortcut does the same, from anywhere but a text field
  await editor.canvas().click({ position: { x: 30, y: 200 } });
  await page.keyboard.press('Shift+L');
  await expect.poll(async () => new Set(positions(await editor.autosaved()).map((p) => JSON.stringify(p))).size).toBe(4);
  await expect(page.getByRole('button', { name: 'Redo' })).toBeDisabled();
});

test('the studio with the Cobot example (the README screenshot)', async ({ page }) => {
  const editor = new EditorPage(page);
  const studio = new StudioPage(page);
  await studio.open();
  await editor.fileMenu('Example: Cobot keyframes (Panda)');
  await expect(editor.state('Above pick')).toBeVisible();
  await studio.waitForMeshes();
  await editor
    .state('Above pick')
    .getByRole('button', { name: /^Gripper position/ })
    .click();
  await expect(editor.inspector().getByRole('heading', { name: 'Position Match' })).toBeVisible();
  await dismissNotice(page);
  await studio.waitForFrames(60);
  await editor.settle();
  await page.screenshot({ path: shotPath('screenshot') });
});

test('zoomed out past legible text, rows and transition labels keep their names and tooltips but draw no text, states keep their size', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.openExample('Cobot keyframes (Panda)', 'Above pick');
  const canvas = editor.canvas();
  const row = canvas.getByRole('button', { name: /^Gripper position, Position Match/ }).first();
  const rowName = row.locator('.item-name');
  const label = canvas.locator('.edge-label').first();
  await expect(canvas).not.toHaveClass(/far-out/);
  await expect(rowName).toBeVisible();
  // a state's size in canvas units (its rows' text decides its width)
  const stateSize = async () => {
    const [box, zoom] = [await editor.state('Above pick').boundingBox(), await editor.zoom()];
    return { width: Math.round(box!.width / zoom), height: Math.round(box!.height / zoom) };
  };
  const size = await stateSize();
  for (let i = 0; i < 8 && !(await canvas.getAttribute('class'))?.includes('far-out'); i++) await page.getByRole('button', { name: 'Zoom Out' }).click();
  await expect(canvas).toHaveClass(/far-out/);
  expect(await editor.zoom()).toBeLessThan(0.4);
  // the text is not drawn (its spans are not even made), the row and the label still are, named and
  // titled as before, and the state keeps its size
  await expect(rowName).toHaveCount(0);
  await expect(canvas.locator('.item-name')).toHaveCount(0);
  expect(await stateSize()).toEqual(size);
  await expect(label.locator('span').first()).toBeHidden();
  await expect(row).toBeVisible();
  await expect(row).toHaveAttribute('title', /Gripper position/);
  await expect(label).toBeVisible();
  await expect(label).toHaveAccessibleName(/^Transition /);
  await expect(canvas.getByRole('button', { name: /^Group Gripper pose/ }).first()).toHaveAttribute('title', 'Gripper pose');
  // back in, the text returns
  for (let i = 0; i < 8 && (await canvas.getAttribute('class'))?.includes('far-out'); i++) await page.getByRole('button', { name: 'Zoom In' }).click();
  await expect(rowName).toBeVisible();
});

test('the minimap shows while a state is off screen, a click on it moves the view there and the wheel zooms', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.openExample('Cobot keyframes (Panda)', 'Above pick');
  const map = page.getByRole('img', { name: 'State machine minimap' });
  await expect(map).toBeHidden(); // fitted: every state in view
  for (let i = 0; i < 4; i++) await page.getByRole('button', { name: 'Zoom In' }).click();
  await editor.settle();
  await expect(map).toBeVisible();
  // one path per kind of state drawn, and the view's mask
  expect(await map.locator('path').count()).toBeGreaterThanOrEqual(3);
  // the view's left edge in canvas units: a click on the map's left side moves the view left
  const viewLeft = () =>
    editor
      .canvas()
      .locator('.react-flow__viewport')
      .evaluate((el) => {
        const m = new DOMMatrixReadOnly(getComputedStyle(el).transform);
        return -m.e / m.a;
      });
  const before = await viewLeft();
  const box = (await map.boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.1, box.y + box.height * 0.5);
  await expect.poll(viewLeft).toBeLessThan(before - 50);
  // the wheel over it zooms, as over the canvas (out here: four Zoom Ins reached the most)
  const zoom = await editor.zoom();
  await page.mouse.wheel(0, 250);
  await expect.poll(() => editor.zoom()).toBeLessThan(zoom / 1.2);
});
