// Page object for the editor (block picker, state canvas, inspector, top bar), by accessible names.
import { expect, type Locator, type Page } from '@playwright/test';
import { readAutosaved } from './autosaved';

export type Box = { name: string; x: number; y: number; width: number; height: number };

/** Two on-screen boxes overlap (touching edges do not count). */
export const boxesOverlap = (a: Box, b: Box) => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

export class EditorPage {
  constructor(readonly page: Page) {}

  async open() {
    await this.page.goto('/');
    await expect(this.canvas()).toBeVisible();
  }

  /** Opens the studio, then an example from the File menu, and waits until `shows` is on the canvas and the view is still. */
  async openExample(title: string, shows: string) {
    await this.open();
    await this.fileMenu(`Example: ${title}`);
    await expect(this.state(shows)).toBeVisible();
    await this.settle();
  }

  canvas(): Locator {
    return this.page.getByRole('region', { name: 'State machine' });
  }

  picker(): Locator {
    return this.page.getByRole('navigation', { name: 'Block picker' });
  }

  inspector(): Locator {
    return this.page.getByRole('complementary', { name: 'Inspector' });
  }

  block(label: string): Locator {
    return this.picker().getByRole('button', { name: `${label} block`, exact: true });
  }

  /** A state node on the canvas ("State Wave", "Power On Power On"). */
  state(name: string): Locator {
    return this.canvas().getByRole('group', { name: new RegExp(`^(State|Power On|Power Off) ${name}$`) });
  }

  /** The canvas's zoom (React Flow's viewport scale). */
  zoom(): Promise<number> {
    return this.canvas()
      .locator('.react-flow__viewport')
      .evaluate((el) => new DOMMatrixReadOnly(getComputedStyle(el).transform).a);
  }

  /** Waits until the view stops moving (fit and pan animations done). */
  async settle() {
    const viewport = this.canvas().locator('.react-flow__viewport');
    let last = '';
    await expect
      .poll(
        async () => {
          const now = await viewport.evaluate((el) => getComputedStyle(el).transform);
          const still = now === last;
          last = now;
          return still;
        },
        { intervals: [150, 150, 150, 250, 250, 500] },
      )
      .toBe(true);
  }

  /** On-screen boxes of the state nodes and of the transition labels. */
  boxes(): Promise<{ nodes: Box[]; labels: Box[]; pane: Box }> {
    return this.canvas().evaluate((root) => {
      const box = (el: Element, name: string) => {
        const r = el.getBoundingClientRect();
        return { name, x: r.x, y: r.y, width: r.width, height: r.height };
      };
      return {
        nodes: [...root.querySelectorAll('.react-flow__node')].map((n) => box(n, n.getAttribute('aria-label') ?? '')),
        labels: [...root.querySelectorAll('.edge-label')].map((n) => box(n, n.getAttribute('aria-label') ?? '')),
        pane: box(root, 'pane'),
      };
    });
  }

  async screenshot(name: string) {
    await this.page.screenshot({ path: `test-results/screenshots/editor-${name}.png` });
  }

  /** Drags a picker block onto an empty spot of the canvas, `dx`/`dy` from its top-left corner. */
  async dragBlockToCanvas(label: string, dx: number, dy: number) {
    await this.block(label).dragTo(this.canvas(), { targetPosition: { x: dx, y: dy } });
  }

  async dragBlockIntoState(label: string, state: string) {
    await this.block(label).dragTo(
      this.state(state)
        .getByRole('list', { name: `Properties of ${state}` })
        .locator('li')
        .last(),
    );
  }

  async renameState(from: string, to: string) {
    await this.state(from).getByText(from, { exact: true }).dblclick();
    const input = this.page.getByRole('textbox', { name: `Rename ${from}` });
    await input.fill(to);
    await input.press('Enter');
    await expect(this.state(to)).toBeVisible();
  }

  /** Drags from one state's outgoing handle to another's incoming handle with the mouse. */
  async connect(from: string, to: string) {
    const source = this.state(from).locator('.react-flow__handle.source');
    const target = this.state(to).locator('.react-flow__handle.target');
    const a = (await source.boundingBox())!;
    const b = (await target.boundingBox())!;
    await this.page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
    await this.page.mouse.down();
    await this.page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2 + 20, { steps: 3 });
    await this.page.mouse.move(b.x + b.width / 2, b.y + b.height / 2, { steps: 3 });
    await this.page.mouse.up();
  }

  edge(from: string, to: string): Locator {
    return this.canvas().getByRole('button', { name: new RegExp(`^Transition ${from} to ${to}:`) });
  }

  /** Clicks a transition's arrow a quarter of the way along it (away from its label, which sits at the middle). */
  async clickTransitionArrow(from: string, to: string) {
    const id = await this.edge(from, to).getAttribute('data-transition-id');
    const at = await this.canvas()
      .locator(`.transition[data-transition-id="${id}"] .transition-hit`)
      .evaluate((path: SVGPathElement) => {
        const p = path.getPointAtLength(path.getTotalLength() / 4);
        const m = path.getScreenCTM()!;
        return { x: p.x * m.a + p.y * m.c + m.e, y: p.x * m.b + p.y * m.d + m.f };
      });
    await this.page.mouse.click(at.x, at.y);
  }

  async fileMenu(item: string) {
    await this.page.getByRole('button', { name: 'File ▾' }).click();
    await this.page.getByRole('menuitem', { name: item }).click();
  }

  /** The program as autosaved in the browser (what a reload restores). */
  autosaved(): Promise<unknown> {
    return readAutosaved(this.page);
  }

  async exportToFile(): Promise<{ path: string; name: string; text: string }> {
    const download = this.page.waitForEvent('download');
    await this.fileMenu('Export .brio.json');
    const file = await download;
    const path = `test-results/downloads/${file.suggestedFilename()}`;
    await file.saveAs(path);
    const { readFileSync } = await import('node:fs');
    return { path, name: file.suggestedFilename(), text: readFileSync(path, 'utf8') };
  }

  async importFile(path: string) {
    await this.page.getByLabel('Import a program file').setInputFiles(path);
  }
}
