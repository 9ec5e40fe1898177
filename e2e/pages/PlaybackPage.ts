// Page object for playback and the simulator's scene tools: what a person sees and uses, by
// accessible names, plus read-only access to the live solver data for assertions.
import { expect, type Locator, type Page } from '@playwright/test';
import { readAutosaved } from './autosaved';

type Vec3 = [number, number, number];

export class PlaybackPage {
  constructor(readonly page: Page) {}

  async open() {
    await this.page.goto('/');
    await expect(this.page.getByRole('region', { name: 'Robot simulator' })).toBeVisible();
  }

  async openExample(title: string) {
    await this.page.getByRole('button', { name: 'File ▾' }).click();
    await this.page.getByRole('menuitem', { name: `Example: ${title}` }).click();
  }

  controls(): Locator {
    return this.page.getByRole('toolbar', { name: 'Playback controls' });
  }

  button(name: string): Locator {
    return this.controls().getByRole('button', { name, exact: true });
  }

  mode(): Locator {
    return this.page.getByTestId('playback-mode');
  }

  events(): Locator {
    return this.page.getByRole('group', { name: 'Simulated events' });
  }

  async showTab(name: 'Joints' | 'Costs' | 'Event log') {
    await this.page
      .getByRole('tablist', { name: 'Playback views' })
      .getByRole('tab', { name: new RegExp(`^${name}`) })
      .click();
  }

  /** The event log (opens its tab). */
  async eventLog(): Promise<Locator> {
    await this.showTab('Event log');
    return this.page.getByRole('region', { name: 'Event log' });
  }

  canvas(): Locator {
    return this.page.getByRole('region', { name: 'State machine' });
  }

  /** The state node the run is in (marked aria-current on the canvas). */
  activeStateNode(): Locator {
    return this.canvas().locator('[aria-current="step"]');
  }

  scene(): Locator {
    return this.page.getByRole('toolbar', { name: 'Scene' });
  }

  status(): Locator {
    return this.page.getByRole('status', { name: 'Solver status' });
  }

  async solvedFrames(): Promise<number> {
    return Number(await this.status().getAttribute('data-frames'));
  }

  /** Waits until the solver loop has produced `n` more frames. */
  async waitForMoreFrames(n: number) {
    const start = await this.solvedFrames();
    await expect.poll(() => this.solvedFrames(), { timeout: 30_000 }).toBeGreaterThanOrEqual(start + n);
  }

  jointValue(name: string): Promise<number> {
    return this.page.evaluate((n) => {
      const s = window.__brio!.live.getState();
      return s.jointValues[s.jointNames.indexOf(n)];
    }, name);
  }

  jointNames(): Promise<string[]> {
    return this.page.evaluate(() => [...window.__brio!.live.getState().jointNames]);
  }

  linkPosition(link: string): Promise<Vec3 | null> {
    return this.page.evaluate((l) => window.__brio!.live.getState().lastState?.frames.find((f) => f.link === l)?.world.translation ?? null, link);
  }

  /** The smallest distance the solver reports between `shape` and any robot body in the last frame. */
  proximityTo(shape: string): Promise<number | null> {
    return this.page.evaluate((name) => {
      const near = window.__brio!.live.getState().lastState?.proximity.filter((p) => p.shape1 === name || p.shape2 === name) ?? [];
      return near.length ? Math.min(...near.map((p) => p.distance)) : null;
    }, shape);
  }

  /** Where a world point shows on the page. */
  project(p: Vec3): Promise<{ x: number; y: number }> {
    return this.page.evaluate((q) => window.__brioProject!(q), p);
  }

  /** Presses at a world point (a gizmo's centre) and drags to another point on the page. */
  async dragFrom(world: Vec3, to: { x: number; y: number }) {
    const a = await this.project(world);
    await this.page.mouse.move(a.x, a.y);
    await this.page.mouse.down();
    await this.page.mouse.move((a.x + to.x) / 2, (a.y + to.y) / 2, { steps: 6 });
    await this.page.mouse.move(to.x, to.y, { steps: 6 });
    await this.page.mouse.up();
  }

  autosaved() {
    return readAutosaved<{ environment: { name: string; pose: { translation: Vec3 } }[]; states: { items: unknown[] }[] }>(this.page);
  }

  async screenshot(name: string) {
    await this.page.screenshot({ path: `test-results/screenshots/playback-${name}.png` });
  }
}
