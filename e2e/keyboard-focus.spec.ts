// Issue 9, point 8: keyboard and focus. The Help dialog takes the focus, keeps Tab inside and closes
// with Escape whether opened with its button or the ? key; a state reached with Tab shows a focus
// ring; Escape on the File menu gives the focus back to the File button.
import type { Page } from '@playwright/test';
import { expect, test } from './test';
import { EditorPage } from './pages/EditorPage';

const focusInDialog = (page: Page) => page.evaluate(() => !!document.activeElement?.closest('[role="dialog"]'));

for (const how of ['the ? button', 'the ? key'] as const) {
  test(`Help opened with ${how} takes the focus, keeps Tab inside and closes with Escape`, async ({ page }) => {
    const editor = new EditorPage(page);
    await editor.open();
    const helpButton = page.getByRole('button', { name: 'Help and shortcuts' });
    if (how === 'the ? button') await helpButton.click();
    else {
      await editor
        .canvas()
        .locator('.react-flow__pane')
        .click({ position: { x: 20, y: 20 } });
      await page.keyboard.press('?');
    }
    const dialog = page.getByRole('dialog', { name: 'Help and shortcuts' });
    await expect(dialog).toBeVisible();
    await expect.poll(() => focusInDialog(page)).toBe(true);
    for (let i = 0; i < 4; i++) {
      await page.keyboard.press('Tab');
      expect(await focusInDialog(page), `after Tab ${i + 1}`).toBe(true);
    }
    await page.keyboard.press('Shift+Tab');
    expect(await focusInDialog(page)).toBe(true);
    await page.keyboard.press('Escape');
    await expect(dialog).toBeHidden();
    if (how === 'the ? button') await expect(helpButton).toBeFocused();
  });
}

test('a state reached with Tab shows a visible focus ring', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.open();
  await editor.fileMenu('Example: Kiosk (Pepper)');
  await expect(editor.state('Idle')).toBeVisible();
  await page.getByRole('searchbox', { name: 'Search blocks' }).focus();
  let onNode = false;
  for (let i = 0; i < 120 && !onNode; i++) {
    await page.keyboard.press('Tab');
    onNode = await page.evaluate(() => document.activeElement?.classList.contains('react-flow__node') ?? false);
  }
  expect(onNode, 'Tab reaches a state').toBe(true);
  const ring = await page.evaluate(() => {
    const node = document.activeElement!.querySelector('.state-node')!;
    const s = getComputedStyle(node);
    return { style: s.outlineStyle, width: parseFloat(s.outlineWidth), color: s.outlineColor };
  });
  expect(ring.style).toBe('solid');
  expect(ring.width).toBeGreaterThanOrEqual(2);
  // Enter selects the focused state; the ring stays while it has the focus
  await page.keyboard.press('Enter');
  await expect(page.locator('.react-flow__node:focus .state-node.selected')).toHaveCount(1);
});

test('Escape on the File menu closes it and gives the focus back to the File button', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.open();
  const file = page.getByRole('button', { name: 'File ▾' });
  await file.click();
  const menu = page.getByRole('menu', { name: 'File' });
  await expect(menu).toBeVisible();
  await expect(menu.getByRole('menuitem').first()).toBeFocused();
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Escape');
  await expect(menu).toBeHidden();
  await expect(file).toBeFocused();
  await expect(file).toHaveAttribute('aria-expanded', 'false');
});
