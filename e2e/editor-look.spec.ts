// Opens the shipped examples and the help overlay, and saves screenshots of the editor to look at.
import { expect, test } from './test';
import { EditorPage } from './pages/EditorPage';

test.use({ viewport: { width: 1440, height: 860 } });

test('the Kiosk and Cobot examples open from the File menu and show their states', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.open();
  await editor.screenshot('fresh');
  await editor.fileMenu('Example: Kiosk (Pepper)');
  await expect(editor.state('Greeting')).toBeVisible();
  await expect(editor.edge('Idle', 'Greeting')).toContainText('person approaches');
  await editor
    .state('Idle')
    .getByRole('button', { name: /^Torso sway/ })
    .click();
  await expect(editor.inspector().getByRole('heading', { name: 'Position Liveliness' })).toBeVisible();
  await editor.screenshot('kiosk');
  await editor.fileMenu('Example: Cobot keyframes (Panda)');
  await expect(editor.state('Above place')).toBeVisible();
  await editor
    .state('Pick')
    .getByRole('button', { name: /^Gripper points down/ })
    .click();
  await expect(editor.inspector().getByRole('spinbutton', { name: 'Rotation roll' })).toHaveValue('180');
  await editor.screenshot('cobot');
  await page.getByRole('button', { name: 'Help and shortcuts' }).click();
  await expect(page.getByRole('dialog', { name: 'Help and shortcuts' })).toContainText('Undo');
  await editor.screenshot('help');
});
