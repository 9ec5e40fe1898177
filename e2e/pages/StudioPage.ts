// Page object for the studio: what a person sees and uses, by accessible names.
import { expect, type Page } from '@playwright/test';

export class StudioPage {
  constructor(readonly page: Page) {}

  async open() {
    await this.page.goto('/');
    await expect(this.page.getByRole('region', { name: 'Robot simulator' })).toBeVisible();
  }

  status() {
    return this.page.getByRole('status', { name: 'Solver status' });
  }

  async solvedFrames(): Promise<number> {
    return Number(await this.status().getAttribute('data-frames'));
  }

  async waitForFrames(n: number) {
    await expect.poll(() => this.solvedFrames(), { timeout: 20_000 }).toBeGreaterThanOrEqual(n);
  }

  async waitForMeshes() {
    await expect(this.status()).toHaveAttribute('data-meshes-done', 'true', { timeout: 30_000 });
  }

  jointValues(): Promise<number[]> {
    return this.page.evaluate(() => [...(window.__brio?.live.getState().jointValues ?? [])]);
  }

  /** Fraction of sampled canvas pixels that differ from the background colour. */
  canvasCoverage(): Promise<number> {
    return this.page.evaluate(() => {
      const canvas = document.querySelector('[data-testid="simulator"] canvas') as HTMLCanvasElement | null;
      if (!canvas) return 0;
      const probe = document.createElement('canvas');
      probe.width = 200;
      probe.height = 120;
      const ctx = probe.getContext('2d')!;
      ctx.drawImage(canvas, 0, 0, probe.width, probe.height);
      const { data } = ctx.getImageData(0, 0, probe.width, probe.height);
      const [br, bg, bb] = [0x1d, 0x23, 0x30];
      let differing = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (Math.abs(data[i] - br) + Math.abs(data[i + 1] - bg) + Math.abs(data[i + 2] - bb) > 60) differing++;
      }
      return differing / (probe.width * probe.height);
    });
  }
}
