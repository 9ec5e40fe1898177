// Issue 9, points 5 and 6: a new link property targets the robot's end effector at its current
// pose (small cost before any edit), and "Use current pose" keyframes a state in one undo step.
import type { Page } from '@playwright/test';
import { expect, test } from './test';
import { EditorPage } from './pages/EditorPage';
import { RobotPage } from './pages/RobotPage';

test.use({ viewport: { width: 1440, height: 860 } });

type Item = { type: string; id: string; name: string; behavior: Record<string, unknown>; goal?: Record<string, unknown>; items?: Item[] };
type Saved = { states: { name: string; items: Item[] }[] };

async function stateItems(editor: EditorPage, state: string): Promise<Item[]> {
  const saved = (await editor.autosaved()) as Saved;
  return saved.states.find((s) => s.name === state)!.items;
}

const flat = (items: Item[]): Item[] => items.flatMap((i) => (i.type === 'group' ? i.items! : [i]));

/** The solver's unweighted cost of objective `id` in the last frame. */
const costOf = (page: Page, id: string) => page.evaluate((n) => window.__brio!.live.getState().lastState?.costs.find((c) => c.name === n)?.cost ?? null, id);

/** Waits until `link` moves less than 1 mm in 300 ms: the preview has brought the robot to the selected state's pose. */
async function settled(page: Page, link: string) {
  const at = () =>
    page.evaluate((l) => window.__brio!.live.getState().lastState?.frames.find((f) => f.link === l)?.world.translation ?? null, link) as Promise<
      number[] | null
    >;
  const moved = async () => {
    const a = await at();
    await page.waitForTimeout(300);
    const b = await at();
    return a && b ? Math.hypot(...a.map((v, i) => v - b[i])) : Infinity;
  };
  await expect.poll(moved, { timeout: 20_000 }).toBeLessThan(1e-3);
}

async function selectState(editor: EditorPage, name: string) {
  await editor.state(name).getByText(name, { exact: true }).click();
  await expect(editor.inspector().getByRole('region', { name: `State ${name}` })).toBeVisible();
}

test('a new Position Match targets the end effector at its pose; Orientation Liveliness too (Panda, Pepper)', async ({ page }) => {
  test.setTimeout(180_000);
  const editor = new EditorPage(page);
  const robot = new RobotPage(page);
  await editor.open();
  await robot.waitForRobot('panda');
  await editor.fileMenu('Example: Cobot keyframes (Panda)');
  await selectState(editor, 'Above pick');
  await settled(page, 'panda_hand'); // the goal is the pose when the block is added: compare it with a still robot
  await editor.block('Position Match').click();
  const link = editor.inspector().getByRole('combobox', { name: 'Link' });
  await expect(link).toHaveValue('panda_hand');
  let added = flat(await stateItems(editor, 'Above pick')).find((i) => i.name === 'Position Match')!;
  const hand = (await page.evaluate(
    () => window.__brio!.live.getState().lastState!.frames.find((f) => f.link === 'panda_hand')!.world.translation,
  )) as number[];
  (added.goal!.value as number[]).forEach((v, i) => expect(v).toBeCloseTo(hand[i], 2));
  await expect.poll(() => costOf(page, added.id), { timeout: 20_000 }).toBeLessThan(0.05);
  await editor.screenshot('default-position-match-panda');

  await editor.fileMenu('Example: Kiosk (Pepper)');
  await robot.waitForRobot('pepper');
  await selectState(editor, 'Idle');
  await editor.block('Orientation Liveliness').click();
  await expect(link).toHaveValue('r_gripper');
  await selectState(editor, 'Idle');
  await editor.block('Position Match').click();
  await expect(link).toHaveValue('r_gripper');
  added = flat(await stateItems(editor, 'Idle')).find((i) => i.name === 'Position Match')!;
  await expect.poll(() => costOf(page, added.id), { timeout: 20_000 }).toBeLessThan(0.05);
  await editor.screenshot('default-position-match-pepper');
});

test('"Use current pose" captures every joint, or a link pose, as one undoable edit', async ({ page }) => {
  test.setTimeout(180_000);
  const editor = new EditorPage(page);
  const robot = new RobotPage(page);
  await editor.open();
  await robot.waitForRobot('panda');
  await editor.fileMenu('Example: Cobot keyframes (Panda)');
  await selectState(editor, 'Pick');
  const capture = editor.inspector().getByRole('group', { name: 'Use current pose' });
  await expect.poll(() => page.evaluate(() => window.__brio!.live.getState().frame), { timeout: 20_000 }).toBeGreaterThan(30);
  const before = await stateItems(editor, 'Pick');

  await capture.getByRole('button', { name: 'Capture all joints' }).click();
  await expect.poll(async () => (await stateItems(editor, 'Pick')).length).toBe(before.length + 1);
  const group = (await stateItems(editor, 'Pick'))[0];
  const joints = await page.evaluate(() => window.__brio!.live.getState().jointNames.filter((n) => !n.includes('finger_joint2')));
  expect(group).toMatchObject({ type: 'group', name: 'Captured joint pose', priority: 'high' });
  expect(group.items!.map((i) => i.behavior.joint)).toEqual(expect.arrayContaining(joints.filter((n) => n.startsWith('panda_joint'))));
  expect(group.items!.every((i) => i.behavior.kind === 'JointMatch' && typeof i.goal!.value === 'number')).toBe(true);
  await expect(editor.state('Pick').getByRole('button', { name: /^Group Captured joint pose, high priority/ })).toBeVisible();
  await editor.screenshot('capture-joints');

  // one Undo takes the whole capture back
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Control+z');
  await expect.poll(async () => JSON.stringify(await stateItems(editor, 'Pick'))).toBe(JSON.stringify(before));

  // a link pose: the state's own gripper position and orientation take the solved pose
  await selectState(editor, 'Pick');
  await expect(capture.getByRole('combobox', { name: 'Capture link' })).toHaveValue('panda_hand');
  const pose = await page.evaluate(() => window.__brio!.live.getState().lastState!.frames.find((f) => f.link === 'panda_hand')!.world);
  await capture.getByRole('button', { name: 'Capture panda_hand pose' }).click();
  await expect.poll(async () => JSON.stringify(await stateItems(editor, 'Pick'))).not.toBe(JSON.stringify(before));
  const after = flat(await stateItems(editor, 'Pick'));
  expect(after.length).toBe(flat(before).length); // matched, not added
  const position = after.find((i) => i.behavior.kind === 'PositionMatch' && i.behavior.link === 'panda_hand')!;
  (position.goal!.value as number[]).forEach((v, i) => expect(v).toBeCloseTo(pose.translation[i], 2));
  const orientation = after.find((i) => i.behavior.kind === 'OrientationMatch' && i.behavior.link === 'panda_hand')!;
  (orientation.goal!.value as number[]).forEach((v, i) => expect(Math.abs(v)).toBeCloseTo(Math.abs(pose.rotation[i]), 1));
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Control+z');
  await expect.poll(async () => JSON.stringify(await stateItems(editor, 'Pick'))).toBe(JSON.stringify(before));
});
