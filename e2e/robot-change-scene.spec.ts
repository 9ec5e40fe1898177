// Issue 9, point 11 and the smaller defects of point 12 around robots and files: after a robot
// change the obstacles keep their world place, the camera frames robot and obstacles, and an
// obstacle inside the new robot is a problem; the status bar shows solved and drawn rates; Problems
// name a preset by its name; Export uses the saved name; number fields show what serves.
import { expect, test } from './test';
import { EditorPage } from './pages/EditorPage';
import { PlaybackPage } from './pages/PlaybackPage';
import { RobotPage } from './pages/RobotPage';

test.use({ viewport: { width: 1440, height: 860 } });

test('Kiosk on UR5: the counter keeps its place, is in view, and is flagged as intersecting the robot', async ({ page }) => {
  test.setTimeout(180_000);
  const editor = new EditorPage(page);
  const robot = new RobotPage(page);
  const pb = new PlaybackPage(page);
  await editor.open();
  await robot.waitForRobot('panda');
  await editor.fileMenu('Example: Kiosk (Pepper)');
  await robot.waitForRobot('pepper');
  const problems = page.getByRole('region', { name: 'Problems' });
  await expect(problems).toContainText('none');

  await robot.choosePreset('UR5');
  await robot.waitForRobot('ur5');
  const saved = (await editor.autosaved()) as { environment: { name: string; pose: { translation: number[] } }[] };
  expect(saved.environment[0]).toMatchObject({ name: 'counter', pose: { translation: [0.85, 0, 0.35] } });
  // the solver's report of the first frame says the counter and the arm overlap (collision
  // avoidance then pulls the arm out), and Problems says so
  const flagged = problems.getByRole('button', { name: /obstacle “counter” intersects UR5 \((forearm|wrist)/ });
  await expect(flagged).toBeVisible({ timeout: 20_000 });
  await expect(flagged).toContainText('at its start pose');

  // robot and counter both in the view
  const view = (await page.getByTestId('simulator').boundingBox())!;
  const inView = (p: { x: number; y: number }) => p.x > view.x && p.x < view.x + view.width && p.y > view.y && p.y < view.y + view.height;
  // (the program is refused on the UR5, so it stands at its start pose: base at the origin, arm out along the counter)
  for (const point of [
    [0, 0, 0],
    [0, 0, 0.1],
    [0.85, 0, 0.35],
    [1, 0.5, 0.7],
    [0.7, -0.5, 0],
    [1, -0.5, 0.7],
  ] as [number, number, number][])
    expect(inView(await pb.project(point)), `world point ${point} on screen`).toBe(true);
  await page.screenshot({ path: 'test-results/screenshots/robot-change-obstacle.png' });

  // back on Pepper the counter clears
  await robot.choosePreset('Pepper');
  await robot.waitForRobot('pepper');
  await expect(problems.getByRole('button', { name: /obstacle “counter”/ })).toHaveCount(0, { timeout: 20_000 });
});

test('status bar shows solved and drawn frames; Problems call Pepper Pepper; Export after Save as uses the saved name', async ({ page }) => {
  test.setTimeout(180_000);
  const editor = new EditorPage(page);
  const robot = new RobotPage(page);
  await editor.open();
  await robot.waitForRobot('panda');
  const status = page.getByRole('status', { name: 'Solver status' });
  await expect.poll(async () => Number((await status.getByTestId('solved-fps').textContent())!.split(' ')[0]), { timeout: 20_000 }).toBeGreaterThan(0);
  await expect.poll(async () => Number((await status.getByTestId('drawn-fps').textContent())!.split(' ')[0]), { timeout: 20_000 }).toBeGreaterThan(0);
  await expect(status).toContainText(/60 Hz · \d+ solved\/s · \d+ fps drawn/);

  await editor.fileMenu('Example: Cobot keyframes (Panda)');
  await robot.choosePreset('Pepper');
  await robot.waitForRobot('pepper');
  const problems = page.getByRole('region', { name: 'Problems' });
  await expect(problems).toContainText('Pepper has no link “panda_hand”');
  await expect(problems).not.toContainText('JulietteY20MP');

  await editor.fileMenu('Save as…');
  const dialog = page.getByRole('dialog', { name: 'Save as' });
  await dialog.getByRole('textbox', { name: 'Save under the name' }).fill('Pick and place');
  await dialog.getByRole('button', { name: 'Save' }).click();
  const exported = await editor.exportToFile();
  expect(exported.name).toBe('pick-and-place.brio.json');
});

test('number fields show 2 to 4 decimals, the whole value in their title', async ({ page }) => {
  const editor = new EditorPage(page);
  const robot = new RobotPage(page);
  await editor.open();
  await robot.waitForRobot('panda');
  await editor.fileMenu('Example: Cobot keyframes (Panda)');
  await editor.state('Pick').getByText('Pick', { exact: true }).click();
  const capture = editor.inspector().getByRole('group', { name: 'Use current pose' });
  await expect.poll(() => page.evaluate(() => window.__brio!.live.getState().frame), { timeout: 20_000 }).toBeGreaterThan(30);
  await capture.getByRole('button', { name: 'Capture panda_hand pose' }).click();
  await editor
    .state('Pick')
    .getByRole('button', { name: /^Gripper position/ })
    .click();
  const x = editor.inspector().getByRole('spinbutton', { name: 'Position x' });
  await expect(x).toHaveValue(/^-?\d+(\.\d{1,4})?$/);
  const full = Number(await x.getAttribute('title'));
  expect(String(full).split('.')[1]?.length ?? 0).toBeGreaterThan(4); // a solved pose has more digits than serve
  expect(Number(await x.inputValue())).toBeCloseTo(full, 4);
  await editor
    .state('Pick')
    .getByRole('button', { name: /^Gripper points down/ })
    .click();
  const roll = editor.inspector().getByRole('spinbutton', { name: /roll/ }).first();
  await expect(roll).toHaveValue(/^-?\d+(\.\d{1,2})?$/);
  await editor.screenshot('number-fields');
});
