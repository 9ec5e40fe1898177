// The robot as part of the program: changing it re-validates the program's link names (a program the
// solver refuses on the new robot ends the run and cannot be played until it can), and the
// root bounds edited in the Robot dialog are saved in the program (bad values flagged, not saved).
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { expect, test } from './test';
import { EditorPage } from './pages/EditorPage';
import { PlaybackPage } from './pages/PlaybackPage';
import { RobotPage } from './pages/RobotPage';

test('switching the Cobot program to UR5 while it plays flags the Panda links it names and ends the run; back clears them', async ({ page }) => {
  const editor = new EditorPage(page);
  const robot = new RobotPage(page);
  const pb = new PlaybackPage(page);
  await editor.open();
  await robot.waitForRobot('panda');
  await editor.fileMenu('Example: Cobot keyframes (Panda)');
  const problems = page.getByRole('region', { name: 'Problems' });
  await expect(problems).toContainText('none');
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
  await pb.button('Play').click();
  await expect(pb.activeStateNode()).toHaveCount(1, { timeout: 20_000 });

  await robot.choosePreset('UR5');
  await robot.waitForRobot('ur5');
  await expect(problems).toContainText(/error/);
  await expect(problems.getByRole('button').filter({ hasText: 'panda_hand' }).first()).toBeVisible();
  // the solver refused the program and runs none: the page says so and offers no Play
  await expect(page.getByTestId('playback-problem')).toContainText('the solver refused the program: unknown link');
  await expect(pb.mode()).toHaveText('not playable');
  await expect(pb.button('Play')).toBeDisabled();
  await expect(pb.button('Stop')).toBeDisabled();
  await expect(pb.activeStateNode()).toHaveCount(0);
  await page.screenshot({ path: 'test-results/screenshots/robot-change-revalidates.png' });

  await robot.choosePreset('Franka Panda');
  await robot.waitForRobot('panda');
  await expect(problems).toContainText('none');
  await expect(pb.mode()).toHaveText('previewing');
  await expect(page.getByTestId('playback-problem')).toHaveCount(0);
  await expect(pb.button('Play')).toBeEnabled();
});

test('a program naming a robot this studio does not have opens, says so, and cannot play until a robot is chosen', async ({ page }) => {
  const editor = new EditorPage(page);
  const robot = new RobotPage(page);
  const pb = new PlaybackPage(page);
  await editor.open();
  await robot.waitForRobot('panda');
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
  const kiosk = JSON.parse(readFileSync('public/examples/kiosk.brio.json', 'utf8'));
  const path = 'test-results/downloads/kiosk-on-kuka.brio.json';
  mkdirSync('test-results/downloads', { recursive: true });
  writeFileSync(path, JSON.stringify({ ...kiosk, robot: { preset: 'kuka_iiwa' } }));
  await editor.importFile(path);
  await expect(editor.state('Idle')).toBeVisible();
  const banner = page.getByTestId('solver-error');
  await expect(banner).toContainText('The robot could not be loaded');
  await expect(banner).toContainText("there is no robot preset 'kuka_iiwa'");
  await expect(banner).toContainText('Franka Panda stays loaded: choose a robot with the Robot button.');
  // the worker played the program before this one on the Panda: it is dropped, and this one cannot run yet
  await expect(pb.mode()).toHaveText('not playable');
  await expect(pb.button('Play')).toBeDisabled();
  await expect(page.getByTestId('playback-problem')).toHaveCount(0); // the banner is the one alert
  await page.screenshot({ path: 'test-results/screenshots/robot-unknown-preset.png' });

  await robot.choosePreset('Pepper');
  await robot.waitForRobot('pepper');
  await expect(banner).toHaveCount(0);
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
  await pb.button('Play').click();
  await expect(pb.activeStateNode()).toHaveCount(1, { timeout: 20_000 });
});

test('root bounds edited in the Robot dialog are stored in the program; a negative delta is refused', async ({ page }) => {
  const editor = new EditorPage(page);
  const robot = new RobotPage(page);
  await editor.open();
  await robot.waitForRobot('panda');
  await robot.openDialog();
  const bounds = robot.dialog().getByRole('group', { name: 'Root bounds' });
  await bounds.getByRole('textbox', { name: 'x delta' }).fill('0.2');
  await bounds.getByRole('textbox', { name: 'yaw delta' }).fill('30');
  await expect.poll(async () => ((await editor.autosaved()) as { rootBounds: { delta: number }[] } | null)?.rootBounds[0].delta).toBe(0.2);
  const saved = (await editor.autosaved()) as { rootBounds: { delta: number }[] };
  expect(saved.rootBounds[5].delta).toBeCloseTo((30 * Math.PI) / 180, 9);

  await bounds.getByRole('textbox', { name: 'y delta' }).fill('-1');
  await expect(robot.dialog().getByRole('alert')).toContainText('y delta must be 0 or more');
  await expect(bounds.getByRole('textbox', { name: 'y delta' })).toHaveAttribute('aria-invalid', 'true');
  const after = (await editor.autosaved()) as { rootBounds: { delta: number }[] };
  expect(after.rootBounds[1].delta).toBe(0);
});
