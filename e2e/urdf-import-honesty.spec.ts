// URDF honesty (issue 9.7) and one-pass import problems (issue 9.10), as the studio shows them: a
// revolute joint without <limit> and an unknown joint type are refused with the joint's line in
// words; a pasted URDF is named by its <robot name>, not the previous preset's; an imported file
// with bad goal values, a dangling transition and two Power On states lists all of them at once.
import { readFileSync } from 'node:fs';
import { expect, test } from './test';
import { RobotPage } from './pages/RobotPage';

const TWO_LINK = `<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <link name="arm"/>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="2"/></joint>
  <joint name="elbow" type="revolute">
    <parent link="arm"/><child link="tip"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="2"/>
  </joint>
</robot>`;

test('a URDF joint without <limit> or with an unknown type is refused with its line; a pasted URDF keeps its own name', async ({ page }) => {
  const robot = new RobotPage(page);
  await page.goto('/');
  await robot.waitForRobot('panda');
  await robot.openDialog();

  await robot.urdfText().fill(TWO_LINK.replace('    <limit lower="-2" upper="2" effort="1" velocity="2"/>\n', ''));
  await expect(robot.urdfCheck()).toHaveAttribute('data-valid', 'false');
  await expect(robot.urdfCheck()).toContainText("revolute joint 'elbow' has no <limit>");
  await expect(robot.urdfCheck()).toHaveAttribute('data-line', '7');

  await robot.urdfText().fill(TWO_LINK.replace('name="shoulder" type="revolute"', 'name="shoulder" type="spinny"'));
  await expect(robot.urdfCheck()).toContainText("joint 'shoulder' has type 'spinny'");
  await expect(robot.urdfCheck()).not.toContainText('unknown variant');
  await expect(robot.urdfCheck()).toHaveAttribute('data-line', '6');

  await robot.urdfText().fill(TWO_LINK);
  await expect(robot.urdfCheck()).toContainText('Valid: “two_link”');
  await expect(robot.dialog().getByLabel('Name')).toHaveValue('');
  await robot.dialog().getByRole('button', { name: 'Use this URDF' }).click();
  await robot.waitForRobot('custom');
  await expect(robot.robotButton()).toHaveText('Robot: two_link');
});

test('an import with bad goal values, a dangling transition and two Power On states lists every problem at once', async ({ page }) => {
  const program = JSON.parse(readFileSync('public/examples/cobot.brio.json', 'utf8'));
  const state = program.states.find((s: { kind: string; items: unknown[] }) => s.kind === 'state' && s.items.length > 0);
  const property = state.items.find((i: { type: string; goal?: unknown }) => i.type === 'property' && i.goal);
  property.goal.value = 'far away';
  program.transitions[0].to = 'nowhere';
  program.states.find((s: { kind: string }) => s.kind === 'powerOff').kind = 'powerOn';
  await page.goto('/');
  await page
    .getByLabel('Import a program file')
    .setInputFiles({ name: 'broken.brio.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(program)) });
  const problems = page.getByRole('list', { name: 'Import problems' });
  await expect(problems).toContainText('.goal');
  await expect(problems).toContainText('no state with id "nowhere"');
  await expect(problems).toContainText('exactly one Power On state (found 2)');
});
