// Issue 9, point 4: new blocks land in view. A State added by click or Enter goes beside the selected
// state or in the middle of the view, free of the others, and is shown; a behaviour dropped beside a
// state makes a new state that does not sit on it.
import { expect, test } from './test';
import { boxesOverlap, EditorPage, type Box } from './pages/EditorPage';

test.use({ viewport: { width: 1440, height: 860 } });

const inside = (b: Box, pane: Box) => b.x >= pane.x && b.y >= pane.y && b.x + b.width <= pane.x + pane.width && b.y + b.height <= pane.y + pane.height;
const stateNames = (p: unknown) => (p as { states: { name: string }[] }).states.map((s) => s.name);

async function expectInViewAndApart(editor: EditorPage, name: string) {
  await expect(editor.state(name)).toBeVisible();
  await editor.settle();
  const { nodes, pane } = await editor.boxes();
  const node = nodes.find((n) => n.name.startsWith(`${name} (`))!;
  expect(node, name).toBeDefined();
  expect(inside(node, pane), `${name} is on screen`).toBe(true);
  const others = nodes.filter((n) => n !== node);
  expect(
    others.filter((o) => boxesOverlap(node, o)).map((o) => o.name),
    `${name} sits on`,
  ).toEqual([]);
  return node;
}

test('states added with the State block (click and Enter) land in view, free of the others', async ({ page }) => {
  test.setTimeout(120_000); // seven additions, each waiting for the view to settle
  const editor = new EditorPage(page);
  await editor.openExample('Kiosk (Pepper)', 'Greeting');

  // a selected state: the new one goes beside it
  await editor.state('Idle').click();
  const idle = (await editor.boxes()).nodes.find((n) => n.name.startsWith('Idle ('))!;
  await editor.block('State').click();
  const beside = await expectInViewAndApart(editor, 'State');
  const zoom = await editor.zoom();
  expect(Math.hypot(beside.x - idle.x, beside.y - idle.y) / zoom, 'canvas px from Idle').toBeLessThan(700);

  // nothing selected: the middle of the view, with the mouse or the keyboard, again and again:
  // each one on screen, none on another
  for (let i = 2; i <= 7; i++) {
    await page.keyboard.press('Escape'); // clears the selection
    await expect(editor.inspector()).toContainText('Select a state');
    if (i % 2) await editor.block('State').click();
    else {
      await editor.block('State').focus();
      await page.keyboard.press('Enter');
    }
    await expectInViewAndApart(editor, `State ${i}`);
  }
  expect(stateNames(await editor.autosaved())).toContain('State 7');
});

test('after panning far away, a new state is still brought into view, at once', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.openExample('Kiosk (Pepper)', 'Idle');
  await editor.state('Greeting').click();
  // pan the selected state far off screen
  const pane = editor.canvas().locator('.react-flow__pane');
  const box = (await pane.boundingBox())!;
  for (let i = 0; i < 3; i++) {
    await page.mouse.move(box.x + box.width - 30, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + 30, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
  }
  // wholly off screen, it is jumped to, not slid to (a slide redraws the states it passes, frame by
  // frame): the views drawn over the half second after the click are the one before and the one after
  await editor.block('State').focus();
  const views = await page.evaluate(async () => {
    const viewport = document.querySelector<HTMLElement>('.react-flow__viewport')!;
    const seen = [viewport.style.transform];
    (document.activeElement as HTMLElement).click();
    for (const end = performance.now() + 500; performance.now() < end;) {
      await new Promise(requestAnimationFrame);
      if (seen.at(-1) !== viewport.style.transform) seen.push(viewport.style.transform);
    }
    return seen;
  });
  expect(views, 'the views drawn').toHaveLength(2);
  await expectInViewAndApart(editor, 'State');
});

test('a behaviour dropped beside a state makes a new state that does not sit on it', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.openExample('Kiosk (Pepper)', 'Idle');
  const { nodes, pane } = await editor.boxes();
  const idle = nodes.find((n) => n.name.startsWith('Idle ('))!;
  // just right of Idle's border: on the empty canvas, but a new state there would cover Idle
  await editor.dragBlockToCanvas('Joint Limits', idle.x + idle.width + 12 - pane.x, idle.y + 20 - pane.y);
  await expect.poll(async () => stateNames(await editor.autosaved()).length).toBe(5);
  const name = stateNames(await editor.autosaved()).find((n) => !['Power On', 'Idle', 'Greeting', 'Power Off'].includes(n))!;
  await expectInViewAndApart(editor, name);
  await expect(editor.state(name).getByRole('button', { name: /^Joint Limits/ })).toBeVisible();
});

test('a behaviour dropped on a state’s header goes into that state', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.openExample('Kiosk (Pepper)', 'Idle');
  await editor.block('Joint Limits').dragTo(editor.state('Idle').locator('.state-header'));
  await expect(editor.state('Idle').getByRole('button', { name: /^Joint Limits/ })).toBeVisible();
  expect(stateNames(await editor.autosaved())).toHaveLength(4);
});
