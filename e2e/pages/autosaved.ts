// The program as autosaved in the browser (what a reload restores), read once the top bar says the
// last edit is written (the studio writes it when the edits pause).
import { expect, type Page } from '@playwright/test';

export async function readAutosaved<T = unknown>(page: Page): Promise<T | null> {
  await expect(page.locator('.doc-state')).toHaveAttribute('data-autosave', 'saved');
  return page.evaluate(() => JSON.parse(localStorage.getItem('brio.autosave') ?? 'null')?.program ?? null);
}
