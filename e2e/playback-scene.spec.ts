// The simulator's editing and export, end to end in real Chromium with the real solver: drag a
// goal gizmo and the hand follows; an obstacle in the robot's path is avoided; a run exports.
import { readFileSync } from 'node:fs';
import { expect, test } from './test';
import { PlaybackPage } from './pages/PlaybackPage';

type Vec3 = [number, number, number];
const dist = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

async function openCobot(pb: PlaybackPage) {
  await pb.open();
  await pb.openExample('Cobot keyframes (Panda)');
  await expect(pb.status()).toContainText('Franka Panda', { timeout: 30_000 });
  await expect(pb.status()).toHaveAttribute('data-meshes-done', 'true', { timeout: 30_000 });
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
}

test('dragging a position goal gizmo edits the program and the hand follows', async ({ page }) => {
  const pb = new PlaybackPage(page);
  await openCobot(pb);
  const goalButton = pb
    .canvas()
    .getByRole('group', { name: 'State Above pick' })
    .getByRole('button', { name: /^Gripper position, Position Match/ });
  await goalButton.click();
  const original: Vec3 = [0.5, 0.25, 0.45];
  await expect.poll(async () => dist((await pb.linkPosition('panda_hand'))!, original), { timeout: 20_000 }).toBeLessThan(0.02);
  await pb.screenshot('goal-selected');

  const from = await pb.project(original);
  await pb.dragFrom(original, { x: from.x - 50, y: from.y + 40 });
  const goal = async (): Promise<Vec3> => {
    const program = (await pb.autosaved()) as unknown as {
      states: { id: string; items: { type: string; items?: { id: string; goal: { value: Vec3 } }[] }[] }[];
    };
    const group = program.states.find((s) => s.id === 'above-pick')!.items.find((i) => i.type === 'group')!;
    return group.items!.find((p) => p.id === 'above-pick-position')!.goal.value;
  };
  await expect.poll(async () => dist(await goal(), original), { timeout: 10_000 }).toBeGreaterThan(0.03);
  const moved = await goal();
  await expect.poll(async () => dist((await pb.linkPosition('panda_hand'))!, moved), { timeout: 20_000 }).toBeLessThan(0.02);
  await pb.screenshot('goal-dragged');

  // The drag is one undoable edit: undo puts the goal back and the hand returns.
  await page.keyboard.press('Control+z');
  await expect.poll(async () => dist(await goal(), original), { timeout: 10_000 }).toBeLessThan(1e-9);
  await expect.poll(async () => dist((await pb.linkPosition('panda_hand'))!, original), { timeout: 20_000 }).toBeLessThan(0.02);
});

test("a box added in the robot's path is avoided: proximity stays positive through the run", async ({ page }) => {
  const pb = new PlaybackPage(page);
  await openCobot(pb);
  await pb.scene().getByRole('combobox', { name: 'Add object' }).selectOption('Box');
  await expect(pb.scene().getByTestId('selected-shape')).toHaveText('box 1');
  const program = async () => (await pb.autosaved())!;
  const start = (await program()).environment.find((s) => s.name === 'box 1')!.pose.translation;
  // Drag the box by its gizmo's centre to between the pick and place waypoints.
  await pb.dragFrom(start, await pb.project([0.5, 0, 0.42]));
  await expect
    .poll(async () => Math.abs((await program()).environment.find((s) => s.name === 'box 1')!.pose.translation[1]), { timeout: 10_000 })
    .toBeLessThan(0.12);
  const placed = (await program()).environment.find((s) => s.name === 'box 1')!.pose.translation;
  await pb.scene().getByRole('checkbox', { name: 'Proximity lines' }).check();

  await pb.button('Play').click();
  const distances: number[] = [];
  const deadline = Date.now() + 9000;
  while (Date.now() < deadline) {
    const d = await pb.proximityTo('box 1');
    if (d !== null) distances.push(d);
    await page.waitForTimeout(100);
  }
  await pb.screenshot('box-in-path');
  expect(distances.length).toBeGreaterThan(5); // the arm came near the box…
  expect(Math.min(...distances)).toBeGreaterThan(0); // …and never touched it
  console.log(
    `box at [${placed.map((v) => v.toFixed(2))}], closest approach ${(Math.min(...distances) * 1000).toFixed(1)} mm over ${distances.length} samples`,
  );
});

test('a run ends at Power Off and exports as CSV and JSON with one row per solved frame', async ({ page }) => {
  const pb = new PlaybackPage(page);
  await openCobot(pb);
  await pb.controls().getByRole('combobox', { name: 'Playback speed' }).selectOption('0.5');
  await pb.button('Play').click();
  await expect(pb.activeStateNode()).toHaveAttribute('aria-label', 'State Pick', { timeout: 20_000 });
  await page.keyboard.press('1'); // Pick's first (only) event: "stop"
  await expect(pb.activeStateNode()).toHaveAttribute('aria-label', 'Power Off Power Off');
  await expect(pb.mode()).toHaveText('ended', { timeout: 20_000 }); // after the blend and the robot settling
  const exporter = page.getByRole('group', { name: 'Trajectory export' });
  await expect(exporter).toContainText('frames recorded');

  const [csvDownload] = await Promise.all([page.waitForEvent('download'), exporter.getByRole('button', { name: 'Export CSV' }).click()]);
  expect(csvDownload.suggestedFilename()).toBe('Cobot-keyframes-trajectory.csv');
  const rows = readFileSync((await csvDownload.path())!, 'utf8')
    .trim()
    .split('\n');
  const header = rows[0].split(',');
  expect(header.slice(0, 10)).toEqual(['t', 'state', 'events', 'base_x', 'base_y', 'base_z', 'base_qx', 'base_qy', 'base_qz', 'base_qw']);
  expect(header.slice(10)).toEqual(await pb.jointNames());
  const data = rows.slice(1).map((r) => r.split(','));
  expect(data.length).toBeGreaterThan(30);
  expect(data[0].slice(0, 3)).toEqual(['0', 'Power On', 'start at Power On']);
  const times = data.map((r) => Number(r[0]));
  expect(times.every((t, i) => i === 0 || t > times[i - 1])).toBe(true);
  expect(data.every((r) => r.length === header.length && r.slice(3).every((v) => Number.isFinite(Number(v))))).toBe(true);
  expect(data.map((r) => r[1])).toContain('Pick');
  expect(rows.some((r) => r.includes('timer 2 s: Above pick → Pick'))).toBe(true);

  const [jsonDownload] = await Promise.all([page.waitForEvent('download'), exporter.getByRole('button', { name: 'Export JSON' }).click()]);
  const json = JSON.parse(readFileSync((await jsonDownload.path())!, 'utf8'));
  expect(json).toMatchObject({ format: 'brio.trajectory', version: 1, program: 'Cobot keyframes', robot: 'Franka Panda' });
  expect(json.frames).toHaveLength(data.length);
  const log = json.log as { kind: string; to?: string }[];
  expect(log.map((e) => `${e.kind}${e.to ? `→${e.to}` : ''}`)).toEqual(['start', 'transition→above-pick', 'transition→pick', 'transition→power-off', 'end']);
  expect(json.frames.some((f: { events: string[] }) => f.events.includes('"stop": Pick → Power Off'))).toBe(true);
  expect(rows.some((r) => r.includes('""stop"": Pick → Power Off'))).toBe(true); // CSV doubles quotes inside a quoted cell
  expect(data.at(-1)![1]).toBe('Power Off');
  // an event row is stamped at its log time; times are rounded; the log names the states
  const stop = json.log.find((e: { kind: string; to?: string }) => e.to === 'power-off') as { time: number; fromName: string; toName: string };
  expect(stop).toMatchObject({ fromName: 'Pick', toName: 'Power Off' });
  expect(Number(data.find((r) => r[2].includes('stop'))![0])).toBe(stop.time);
  expect(rows.slice(1).every((r) => /^\d+(\.\d{1,6})?,/.test(r))).toBe(true);
  await pb.showTab('Costs');
  await pb.screenshot('export-costs');
});
