// The one `test` every spec imports: Playwright's, with a guard that fails the test on any uncaught page
// error or console.error in the page (or a worker), except the allow-listed third-party noise below.
import { test as base, expect } from '@playwright/test';

/** Console errors that are not ours, each with its reason. Keep it short; add a reason with every entry. */
export const CONSOLE_ALLOW: { pattern: RegExp; reason: string }[] = [
  {
    pattern: /GPU stall due to ReadPixels|GL_CLOSE_PATH_NV|WebGL: INVALID_ENUM|Automatic fallback to software WebGL/i,
    reason: 'SwiftShader (software WebGL in headless Chromium) reports driver notices as console errors',
  },
];

type Guard = { allow: (pattern: RegExp) => void };

export const test = base.extend<{ consoleGuard: Guard }>({
  consoleGuard: [
    async ({ page }, use) => {
      const problems: string[] = [];
      const extra: RegExp[] = [];
      const allowed = (text: string) => CONSOLE_ALLOW.some((a) => a.pattern.test(text)) || extra.some((p) => p.test(text));
      page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
      page.on('console', (msg) => {
        if (msg.type() === 'error' && !allowed(msg.text())) problems.push(`console.error: ${msg.text()}`);
      });
      await use({ allow: (pattern) => extra.push(pattern) });
      expect(problems, 'the page logged errors').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };
