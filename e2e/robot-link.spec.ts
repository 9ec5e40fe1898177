// The Robot link in real Chromium against a real server: the stand-in robot on the Foxglove SDK's
// own WebSocket server (tests/helpers/standInRobot.ts, ports 8766–8770). Kiosk drives it at ≥ 55
// commands/s with its joint names and velocities within the URDF limits, the ghost follows, a robot
// event switches the state; Stop, disconnect and an unarmed link publish nothing; a server that goes
// away and comes back is reported, and nothing is published until the link is armed again.
import type { Locator, Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { receivedRate, StandInRobot } from '../tests/helpers/standInRobot';
import { PlaybackPage } from './pages/PlaybackPage';
import { expect, test } from './test';

/** Chromium reports a refused WebSocket as a console error: that is the test's doing, not the app's. */
const REFUSED = /WebSocket connection to 'ws:\/\/127\.0\.0\.1:87\d\d\/' failed/;
const PEPPER_LIMITS = (() => {
  const urdf = readFileSync('robots/pepper/pepper.urdf', 'utf8');
  const limits = new Map<string, number>();
  for (const m of urdf.matchAll(/<joint name="([^"]+)"[\s\S]*?<\/joint>/g)) {
    const v = m[0].match(/velocity="([\d.eE+-]+)"/);
    if (v) limits.set(m[1], Number(v[1]));
  }
  return limits;
})();

class LinkPanel {
  constructor(readonly page: Page) {}
  region(): Locator {
    return this.page.getByRole('region', { name: 'Robot link' });
  }
  async show() {
    await this.page.getByRole('tablist', { name: 'Playback views' }).getByRole('tab', { name: 'Robot link' }).click();
  }
  status(): Locator {
    return this.region().getByRole('status');
  }
  alert(): Locator {
    return this.region().getByRole('alert');
  }
  button(name: string): Locator {
    return this.region().getByRole('button', { name, exact: true });
  }
  stop(): Locator {
    return this.page.getByRole('button', { name: 'Stop robot' });
  }
  /** Arms the link (the button waits for the robot's first joint state) and sees it armed. */
  async arm() {
    await this.button('Arm').click();
    await expect(this.status()).toContainText(/armed · publishing \d+\/s/);
  }
  /** Resolves once `robot` has received more than `n` commands; a timeout shows the link's message (why it stopped). */
  async expectCommands(robot: StandInRobot, n: number) {
    const message = () => this.page.evaluate(() => window.__brioLink!.ui.getState().message);
    const publishing = async () => (robot.commands().length > n ? 'publishing' : `${robot.commands().length} commands; link message: ${await message()}`);
    await expect.poll(publishing, { timeout: 10_000 }).toBe('publishing');
  }
  async connect(url: string) {
    await this.show();
    await this.region().getByLabel('Server').fill(url);
    await this.button('Connect').click();
    await expect(this.status()).toContainText('Connected to brio stand-in robot · 2 topics', { timeout: 20_000 });
  }
  /** The largest |commanded − measured| over the program's joints, read at one moment (Infinity before feedback). */
  worstFollowError(): Promise<number> {
    return this.page.evaluate(() => {
      const live = window.__brio!.live.getState();
      const measured = window.__brioLink!.feedback.getState().positions;
      if (!measured.size) return Infinity;
      return Math.max(...live.jointNames.map((n, i) => Math.abs(live.jointValues[i] - (measured.get(n) ?? Infinity))));
    });
  }
}

async function openKiosk(page: Page) {
  const pb = new PlaybackPage(page);
  await pb.open();
  await pb.openExample('Kiosk (Pepper)');
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
  await pb.waitForMoreFrames(5);
  return pb;
}

/** Commands that arrived later than `ms` after `since` (Date.now()). */
const lateCommands = (robot: StandInRobot, since: number, ms = 100) => robot.commandsAfter(since + ms);

// A run, a robot and its checks: longer than the default minute on a busy two-core machine.
test.describe.configure({ timeout: 180_000 });

test('Kiosk drives the robot: joint names, ≥ 55 commands/s within the velocity limits, the ghost follows, a robot event switches the state', async ({
  page,
  consoleGuard,
}) => {
  consoleGuard.allow(REFUSED); // the robot stops before the page closes; the link retries
  const robot = await new StandInRobot({ port: 8766 }).start();
  try {
    robot.jointStates(false);
    const pb = await openKiosk(page);
    const link = new LinkPanel(page);
    await link.connect(robot.url);
    // Arming checks the robot's joint names: before its first joint state there is nothing to check.
    await expect(link.button('Arm')).toBeDisabled();
    await expect(link.button('Arm')).toHaveAttribute('title', /^waiting for the robot's first joint state/);
    robot.jointStates(true);
    await expect(link.button('Arm')).toBeEnabled();
    await expect(link.status()).toContainText('not armed · nothing is published');
    await expect(link.status()).toContainText(/round trip \d+\.\d ms/);
    await link.arm();
    await expect(link.status()).toContainText(/armed · publishing 0\/s/); // before Play nothing is published
    await expect(link.stop()).toHaveAttribute('data-armed', 'true');
    await pb.button('Play').click();
    await expect(pb.events()).toContainText('Idle', { timeout: 20_000 });

    // The ghost (the robot's own joint states) follows the command: every joint within 0.1 rad.
    await expect.poll(() => link.worstFollowError(), { timeout: 10_000 }).toBeLessThan(0.1);
    await page.getByRole('region', { name: 'Robot simulator' }).screenshot({ path: 'test-results/screenshots/robot-link-ghost.png' });

    // The robot sends the event: the state switches within a frame or two of its arrival.
    robot.event('person approaches');
    await expect(pb.activeStateNode()).toHaveAttribute('aria-label', 'State Greeting', { timeout: 5000 });
    const log = await pb.eventLog();
    await expect(log).toContainText('"person approaches" from the robot: Idle → Greeting');
    // The worker applies the event at its next step; the page's view of playback time when the event
    // arrived is its last drawn frame, stale by up to a render (~100 ms on a busy two-core machine),
    // so the bound here is that, not one 60 Hz step (the headless runner's is exact: realtime.ts).
    const arrived = await page.evaluate(() => window.__brioLink!.ui.getState().lastEvent!.playbackTime!);
    const fired = Number((await log.locator('li', { hasText: 'from the robot' }).locator('time').textContent())!.replace(' s', ''));
    console.log(`robot event: arrived at playback ${arrived.toFixed(3)} s, state switched at ${fired.toFixed(2)} s`);
    expect(fired - arrived).toBeGreaterThanOrEqual(-0.01); // the log rounds to 10 ms
    expect(fired - arrived).toBeLessThanOrEqual(0.25);
    await pb.showTab('Joints');
    await page.getByRole('region', { name: 'Playback details' }).screenshot({ path: 'test-results/screenshots/robot-link-joint-error.png' });
    await link.show();

    await page.waitForTimeout(2000);
    await expect(link.status()).toContainText(/armed · publishing (5[5-9]|6\d)\/s/);
    await link.page.screenshot({ path: 'test-results/screenshots/robot-link-armed.png' });
    await link.region().screenshot({ path: 'test-results/screenshots/robot-link-panel.png' });
    const names = await pb.jointNames();
    const commands = robot.commands();
    expect(commands.length).toBeGreaterThan(120);
    // Checked in plain code and asserted once: an expect() per joint per command took ~2 minutes.
    expect(commands.filter((c) => JSON.stringify(c.name) !== JSON.stringify(names)).map((c) => c.name)).toEqual([]);
    const tooFast = commands.flatMap((c) =>
      c.velocity.flatMap((v, i) => (Math.abs(v) <= (PEPPER_LIMITS.get(c.name[i]) ?? Infinity) * (1 + 1e-6) ? [] : [`${c.name[i]} at ${c.t}: ${v} rad/s`])),
    );
    expect(tooFast, 'commands over the velocity limits').toEqual([]);
    const recent = commands.filter((c) => c.t > commands.at(-1)!.t - 2);
    expect.soft(receivedRate(recent), 'commands per second the robot received').toBeGreaterThanOrEqual(55);

    // The always-visible Stop: nothing arrives 100 ms after it.
    await link.stop().click();
    const stopped = Date.now();
    await expect(link.alert()).toHaveText('stopped by the designer: nothing is published until you arm again');
    await page.waitForTimeout(400);
    expect(lateCommands(robot, stopped)).toEqual([]);
  } finally {
    await robot.stop();
  }
});

test('unarmed publishes nothing; a joint-name mismatch refuses to arm; disconnect stops publishing', async ({ page, consoleGuard }) => {
  consoleGuard.allow(REFUSED); // the first robot goes away while connected; the link retries
  const robot = await new StandInRobot({ port: 8767, urdf: 'robots/nao/nao.urdf' }).start();
  try {
    const pb = await openKiosk(page);
    const link = new LinkPanel(page);
    await link.connect(robot.url);
    await pb.button('Play').click();
    await expect(pb.mode()).toHaveText('playing');
    await page.waitForTimeout(1500);
    expect(robot.commands()).toEqual([]);
    await link.button('Arm').click();
    await expect(link.alert()).toContainText(/^cannot arm: the robot has no joints? named "[^"]+".* \(of the program's 20\); it reports \d+: "/);
    expect(robot.commands()).toEqual([]);
  } finally {
    await robot.stop();
  }

  const pepper = await new StandInRobot({ port: 8768 }).start();
  try {
    const link = new LinkPanel(page);
    await link.button('Disconnect').click();
    await link.connect(pepper.url);
    await link.arm();
    await link.expectCommands(pepper, 30);
    await link.button('Disconnect').click();
    const closed = Date.now();
    await expect(link.status()).toContainText('Not connected');
    await expect(link.alert()).toHaveText('disconnected: stopped publishing');
    await page.waitForTimeout(400);
    expect(lateCommands(pepper, closed)).toEqual([]);
  } finally {
    await pepper.stop();
  }
});

test('a server that goes away and comes back: the status says so, nothing is published until armed again', async ({ page, consoleGuard }) => {
  consoleGuard.allow(REFUSED);
  let robot = await new StandInRobot({ port: 8769 }).start();
  try {
    const pb = await openKiosk(page);
    const link = new LinkPanel(page);
    await link.connect(robot.url);
    await link.arm();
    await pb.button('Play').click();
    await link.expectCommands(robot, 30);

    await robot.stop();
    await expect(link.status()).toContainText('Connection lost: the server at ws://127.0.0.1:8769 went away; retrying', { timeout: 5000 });
    await expect(link.alert()).toHaveText('the server at ws://127.0.0.1:8769 went away: stopped publishing');
    await expect(link.button('Arm')).toBeDisabled();

    robot = await new StandInRobot({ port: 8769 }).start();
    await expect(link.status()).toContainText('Connected again to brio stand-in robot', { timeout: 10_000 });
    await expect(link.status()).toContainText('not armed · nothing is published');
    await page.waitForTimeout(1500);
    expect(robot.commands()).toEqual([]); // the new server's record: nothing since it came back
    await link.arm();
    await link.expectCommands(robot, 30);
    await link.page.screenshot({ path: 'test-results/screenshots/robot-link-reconnected.png' });
  } finally {
    await robot.stop();
  }
});

test('the link settings are saved in this browser, not in the program', async ({ page, consoleGuard }) => {
  consoleGuard.allow(REFUSED); // it connects to a port where nothing serves
  const pb = await openKiosk(page);
  const link = new LinkPanel(page);
  await link.show();
  await link.region().locator('summary', { hasText: 'Topics and rate' }).click();
  await link.region().getByLabel('Command topic').fill('/arm/joint_command');
  await link.region().getByLabel('Rate').selectOption('30');
  await link.region().getByLabel('Server').fill('ws://127.0.0.1:8770');
  await link.button('Connect').click(); // nothing serves there: the URL is saved all the same
  await link.button('Disconnect').click();
  await page.reload();
  await expect(pb.mode()).toHaveText('previewing', { timeout: 30_000 });
  await link.show();
  await link.region().locator('summary', { hasText: 'Topics and rate' }).click();
  await expect(link.region().getByLabel('Command topic')).toHaveValue('/arm/joint_command');
  await expect(link.region().getByLabel('Rate')).toHaveValue('30');
  await expect(link.region().getByLabel('Server')).toHaveValue('ws://127.0.0.1:8770');
  expect(JSON.stringify(await pb.autosaved())).not.toMatch(/joint_command|8770/);
  await link.region().getByLabel('Command topic').fill('joint_command');
  await expect(link.region().getByLabel('Command topic')).toHaveAttribute('aria-invalid', 'true');
});
