// The program as autosaved in the browser (what a reload restores), read once the top bar says the
// last edit is written (the studio writes it when the edits pause). The autosave names each state's
// part (its own key); an autosave of one key holds the states itself.
import { expect, type Page } from '@playwright/test';

export async function readAutosaved<T = unknown>(page: Page): Promise<T | null> {
  await expect(page.locator('.doc-state')).toHaveAttribute('data-autosave', 'saved');
  return page.evaluate(() => {
    const save = JSON.parse(localStorage.getItem('brio.autosave') ?? 'null');
    if (!save?.program) return null;
    if (save.stateParts) save.program.states = save.program.states.map((key: string) => JSON.parse(localStorage.getItem(key) ?? 'null'));
    return save.program;
  });
}
