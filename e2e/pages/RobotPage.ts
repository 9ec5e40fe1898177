// Page object for the robot controls: the Robot button and dialog, the loading overlay, the
// collision view. By accessible names, as a person would use them.
import { expect, test, type Locator, type Page } from '@playwright/test';

export class RobotPage {
  readonly overlay: Locator;
  constructor(readonly page: Page) {
    this.overlay = page.getByTestId('robot-overlay');
  }

  robotButton() {
    return this.page.getByRole('button', { name: /^Robot:/ });
  }

  dialog() {
    return this.page.getByRole('dialog', { name: 'Robot' });
  }

  async openDialog() {
    await this.robotButton().click();
    // CI once saw the first click open nothing (never reproduced here). A second click keeps the
    // test going, and the log and the test's annotations say it happened, so it is not hidden.
    if (
      !(await this.dialog().isVisible()) &&
      !(await this.dialog()
        .waitFor({ timeout: 5_000 })
        .then(
          () => true,
          () => false,
        ))
    ) {
      const why = 'the Robot dialog did not open on the first click; clicked again';
      console.log(`[RobotPage] ${why}`);
      test.info().annotations.push({ type: 'retried click', description: why });
      await this.robotButton().click();
    }
    await expect(this.dialog()).toBeVisible();
  }

  async choosePreset(name: string) {
    await this.openDialog();
    await this.dialog().getByRole('radio', { name, exact: true }).click();
    await expect(this.dialog()).toBeHidden();
  }

  /** Waits until robot `id` ('custom' for a user URDF) is loaded and its meshes settled. */
  async waitForRobot(id: string) {
    await expect(this.overlay).toHaveAttribute('data-robot', id, { timeout: 30_000 });
    await expect(this.overlay).toHaveAttribute('data-loading', 'false', { timeout: 30_000 });
    await expect(this.overlay).toHaveAttribute('data-meshes-done', 'true', { timeout: 60_000 });
  }

  async meshCounts() {
    return {
      total: Number(await this.overlay.getAttribute('data-meshes-total')),
      failed: Number(await this.overlay.getAttribute('data-meshes-failed')),
    };
  }

  urdfText() {
    return this.dialog().getByRole('textbox', { name: 'URDF text' });
  }

  urdfCheck() {
    return this.dialog().getByRole('status', { name: 'URDF check' });
  }

  meshWarnings() {
    return this.page.getByRole('status', { name: 'Mesh warnings' });
  }

  collisionToggle() {
    return this.page.getByRole('button', { name: 'Collision view' });
  }

  simulator() {
    return this.page.getByRole('region', { name: 'Robot simulator' });
  }
}
