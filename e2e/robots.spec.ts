// Every preset in the real browser: picked from the Robot dialog, loaded with zero mesh errors,
// drawn lit and whole (a screenshot each); the URDF editor's live validation; a zip with a
// missing mesh; the collision view.
import { readFileSync } from 'node:fs';
import { expect, test } from './test';
import { zipSync } from 'fflate';
import catalog from '../robots/catalog.json' with { type: 'json' };
import { RobotPage } from './pages/RobotPage';

const shot = (name: string) => `test-results/screenshots/${name}.png`;

// One page visits every preset in turn (a fresh page per preset spent most of its time loading the
// studio again); each is a step of its own, with the same checks and screenshot as before.
test('every preset loads in the viewer with zero mesh errors, each drawn lit and whole', async ({ page }) => {
  test.setTimeout(40_000 * catalog.robots.length);
  const meshErrors: string[] = [];
  page.on('console', (m) => /mesh failed/i.test(m.text()) && meshErrors.push(m.text()));
  const robot = new RobotPage(page);
  await page.goto('/');
  await robot.waitForRobot('panda');
  const order = [...catalog.robots.filter((r) => r.id === 'panda'), ...catalog.robots.filter((r) => r.id !== 'panda')];
  for (const preset of order) {
    await test.step(`preset ${preset.id}`, async () => {
      meshErrors.length = 0;
      if (preset.id !== 'panda') await robot.choosePreset(preset.name);
      await robot.waitForRobot(preset.id);
      await expect(robot.robotButton()).toHaveText(`Robot: ${preset.name}`);
      const counts = await robot.meshCounts();
      expect(counts.failed).toBe(0);
      // a preset whose meshes may not be shipped says so in the status bar, one with meshes counts them
      if ('visuals' in preset && preset.visuals === 'primitives') {
        expect(counts.total).toBe(0);
        await expect(page.getByTestId('status')).toContainText('fitted shapes');
      } else {
        expect(counts.total).toBeGreaterThan(5);
        await expect(page.getByTestId('status')).toContainText(`meshes: ${counts.total}/${counts.total}`);
      }
      expect(meshErrors).toEqual([]);
      await expect(robot.meshWarnings()).toHaveCount(0);
      await page.waitForTimeout(600); // the camera framing and a few rendered frames
      await robot.simulator().screenshot({ path: shot(`robot-${preset.id}`) });
    });
  }
});

test('the URDF editor validates live with line numbers, and an edited URDF becomes the robot', async ({ page }) => {
  const robot = new RobotPage(page);
  await page.goto('/');
  await robot.waitForRobot('panda');
  await robot.openDialog();
  await expect(robot.urdfCheck()).toContainText('Valid: “panda”');
  const text = await robot.urdfText().inputValue();

  await robot.urdfText().fill(text.replace('<child link="panda_link3"/>', '<child link="panda_link33"/>'));
  await expect(robot.urdfCheck()).toHaveAttribute('data-valid', 'false');
  await expect(robot.urdfCheck()).toContainText('panda_link33');
  const line = text.split('\n').findIndex((l) => l.includes('<child link="panda_link3"/>')) + 1;
  const shownLine = Number(await robot.urdfCheck().getAttribute('data-line'));
  expect(shownLine).toBeGreaterThan(line - 10);
  expect(shownLine).toBeLessThanOrEqual(line);
  await expect(robot.dialog().getByRole('button', { name: 'Use this URDF' })).toBeDisabled();
  await robot.dialog().screenshot({ path: shot('robot-urdf-editor-error') });

  await robot.urdfText().fill(text.replace('<robot name="panda"', '<robot name="panda_edited"'));
  await expect(robot.urdfCheck()).toContainText('Valid: “panda_edited”');
  await robot.dialog().getByLabel('Name').fill('My Panda');
  await robot.dialog().getByRole('button', { name: 'Use this URDF' }).click();
  await robot.waitForRobot('custom');
  await expect(robot.robotButton()).toHaveText('Robot: My Panda');
});

test('a zip with a missing mesh loads, shows a placeholder and names the file', async ({ page }) => {
  const stl = readFileSync('robots/ur5/meshes/ur5/collision/base.stl');
  const urdf = `<robot name="zipbot">
  <link name="base"><visual><geometry><mesh filename="package://zipbot/meshes/base.stl"/></geometry></visual></link>
  <link name="arm"><visual><geometry><mesh filename="meshes/elbow.dae"/></geometry></visual></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>`;
  const zip = zipSync({ 'zipbot/urdf/zipbot.urdf': new TextEncoder().encode(urdf), 'zipbot/meshes/base.stl': new Uint8Array(stl) });
  const robot = new RobotPage(page);
  await page.goto('/');
  await robot.waitForRobot('panda');
  await robot.openDialog();
  await robot
    .dialog()
    .getByLabel('URDF or zip file')
    .setInputFiles({ name: 'zipbot.zip', mimeType: 'application/zip', buffer: Buffer.from(zip) });
  await expect(robot.urdfCheck()).toContainText('Valid: “zipbot”');
  await robot.dialog().getByRole('button', { name: 'Use this URDF' }).click();
  await robot.waitForRobot('custom');
  expect(await robot.meshCounts()).toEqual({ total: 2, failed: 1 });
  await expect(robot.meshWarnings()).toContainText('meshes/elbow.dae');
  await expect(robot.robotButton()).toHaveText('Robot: zipbot');
});

test('the collision view shows the collision model over the visuals', async ({ page }) => {
  const robot = new RobotPage(page);
  await page.goto('/');
  await robot.waitForRobot('panda');
  await robot.choosePreset('UR5');
  await robot.waitForRobot('ur5');
  await robot.collisionToggle().click();
  await expect(robot.collisionToggle()).toHaveAttribute('aria-pressed', 'true');
  await page.waitForTimeout(400);
  await robot.simulator().screenshot({ path: shot('robot-ur5-collision') });
});
