// A new user builds a two-state program with the mouse, exports it, reloads (autosave), imports
// the export back, and tries a broken file. Every control is found by its role and accessible name.
import { writeFileSync, mkdirSync } from 'node:fs';
import { expect, test } from './test';
import { boxesOverlap, EditorPage } from './pages/EditorPage';

test.use({ viewport: { width: 1440, height: 860 } });

test('build, connect, export, reload, import, and refuse a broken file', async ({ page }) => {
  test.setTimeout(300_000); // software WebGL in CI makes every pointer move wait for a frame
  mkdirSync('test-results/downloads', { recursive: true });
  const editor = new EditorPage(page);
  await editor.open();
  // A first visit opens the welcome example (the Cobot keyframes on the Panda); New starts from scratch.
  await expect(editor.state('Above pick')).toBeVisible();
  await editor.fileMenu('New');
  await expect(editor.state('Above pick')).toHaveCount(0);
  await expect(editor.state('Power On')).toBeVisible();
  await expect(page.getByRole('button', { name: /^Robot: Franka Panda/ })).toBeVisible({ timeout: 30_000 });

  // two states from the block picker, dragged with the mouse
  await editor.dragBlockToCanvas('State', 260, 140);
  await editor.renameState('State', 'Reach');
  await editor.dragBlockToCanvas('State', 260, 420);
  await editor.renameState('State', 'Rest');
  await editor.dragBlockIntoState('Position Match', 'Reach');
  await editor.dragBlockIntoState('Joint Liveliness', 'Rest');
  await expect(editor.state('Reach').getByRole('button', { name: /^Position Match/ })).toBeVisible();

  // set the property's link and goal in the inspector (link from the robot, never free text)
  await editor
    .state('Reach')
    .getByRole('button', { name: /^Position Match/ })
    .click();
  const inspector = editor.inspector();
  const link = inspector.getByRole('combobox', { name: 'Link' });
  await expect(link.locator('option', { hasText: /^panda_hand$/ })).toHaveCount(1);
  await link.selectOption('panda_hand');
  await inspector.getByRole('spinbutton', { name: 'Position x' }).fill('0.45');
  await inspector.getByRole('spinbutton', { name: 'Position z' }).fill('0.3');
  await inspector.getByRole('spinbutton', { name: 'Position y' }).fill('');
  await expect(inspector.getByRole('alert')).toContainText('Position y');
  await inspector.getByRole('spinbutton', { name: 'Position y' }).fill('-0.1');
  await expect(inspector.getByRole('alert')).toHaveCount(0);
  await expect(editor.state('Reach').getByRole('button', { name: /on panda_hand/ })).toBeVisible();
  await editor.screenshot('property');

  // transitions dragged between states: Power On → Reach (timed), Reach → Rest (event)
  await editor.connect('Power On', 'Reach');
  await expect(editor.edge('Power On', 'Reach')).toContainText('1 s');
  await editor.connect('Reach', 'Rest'); // a new transition is selected in the inspector
  await expect(inspector.getByRole('region', { name: 'Transition' })).toBeVisible();
  await inspector.getByRole('combobox', { name: 'Trigger' }).selectOption('event');
  await inspector.getByRole('textbox', { name: 'Event label' }).fill('person approaches');
  await inspector.getByRole('spinbutton', { name: 'Blend' }).fill('0.8');
  await expect(editor.edge('Reach', 'Rest')).toContainText('person approaches');
  // Rest → Power Off from the state's inspector instead, by keyboard: its chooser lists the states
  // Rest has no transition to yet, made when the chooser is reached
  await editor.state('Rest').getByText('Rest', { exact: true }).click();
  const chooser = inspector.getByRole('combobox', { name: 'New transition to' });
  await expect(chooser.locator('option')).toHaveCount(1); // "Choose a state…" until reached
  await chooser.focus();
  await expect(chooser.locator('option')).toHaveCount(3); // with Reach and Power Off
  await chooser.selectOption('Power Off');
  await inspector.getByRole('button', { name: 'Add transition' }).press('Enter');
  await expect(inspector.getByRole('listitem', { name: 'Transition Rest → Power Off' })).toBeVisible();
  // its "Goes to" holds the target alone until reached, then every state it may go to
  const goesTo = inspector.getByRole('listitem', { name: 'Transition Rest → Power Off' }).getByRole('combobox', { name: 'Goes to' });
  await expect(goesTo.locator('option')).toHaveCount(1);
  await goesTo.focus();
  await expect(goesTo.locator('option')).toHaveCount(2); // Reach and Power Off
  await expect(goesTo.locator('option:checked')).toHaveText('Power Off'); // its kind is not said twice
  await inspector.getByRole('spinbutton', { name: 'After' }).fill('3');
  await expect(editor.edge('Rest', 'Power Off')).toContainText('3 s');
  // a second Reach → Rest is refused with a message
  await editor.connect('Reach', 'Rest');
  await expect(page.getByRole('alert').filter({ hasText: 'already exists' })).toBeVisible();
  await expect(page.getByRole('region', { name: 'Problems' }).or(page.getByLabel('Problems'))).toContainText('none');
  // the three labels apart, though Power On → Reach and Reach → Rest pass close (labelSpread)
  const { labels } = await editor.boxes();
  expect(labels).toHaveLength(3);
  const clashes = labels.flatMap((a, i) =>
    labels
      .slice(i + 1)
      .filter((b) => boxesOverlap(a, b))
      .map((b) => `${a.name} ⟷ ${b.name}`),
  );
  expect(clashes, 'labels on labels').toEqual([]);
  await editor.screenshot('built');

  // undo / redo from the keyboard
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Control+z');
  await expect(editor.edge('Rest', 'Power Off')).toContainText('1 s');
  await page.keyboard.press('Control+Shift+z');
  await expect(editor.edge('Rest', 'Power Off')).toContainText('3 s');

  // a click on a transition's arrow selects it as its label does
  await editor.clickTransitionArrow('Power On', 'Reach');
  await expect(inspector.getByRole('region', { name: 'Transition' })).toBeVisible();
  await expect(inspector.getByRole('spinbutton', { name: 'After' })).toHaveValue('1');
  await expect(editor.edge('Power On', 'Reach')).toHaveClass(/selected/);

  const built = await editor.autosaved();
  const exported = await editor.exportToFile();
  expect(exported.name).toMatch(/\.brio\.json$/);
  expect(JSON.parse(exported.text)).toEqual(built);

  // reload: the autosave brings the program back
  await page.reload();
  await expect(editor.state('Reach')).toBeVisible();
  await expect(editor.edge('Reach', 'Rest')).toContainText('person approaches');
  expect(await editor.autosaved()).toEqual(built);

  // New, then import the exported file: an identical program
  await editor.fileMenu('New');
  await expect(editor.state('Reach')).toHaveCount(0);
  await editor.importFile(exported.path);
  await expect(editor.state('Reach')).toBeVisible();
  expect(await editor.autosaved()).toEqual(built);

  // a broken file: every problem with its JSON path, and the open program untouched
  const broken = JSON.parse(exported.text);
  broken.states[1].position.x = 'left';
  broken.transitions[0].trigger = { type: 'timer', seconds: -2 };
  const brokenPath = 'test-results/downloads/broken.brio.json';
  writeFileSync(brokenPath, JSON.stringify(broken));
  await editor.importFile(brokenPath);
  const dialog = page.getByRole('dialog', { name: 'Cannot import broken.brio.json' });
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('$.states[1].position.x');
  await expect(dialog).toContainText('$.transitions[0].trigger.seconds');
  await expect(dialog).toContainText('was not changed');
  await editor.screenshot('import-errors');
  await dialog.getByRole('button', { name: 'OK' }).click();
  expect(await editor.autosaved()).toEqual(built);
  await expect(editor.state('Reach')).toBeVisible();
});
