// The one `test` every spec imports: Playwright's, with a guard that fails the test on any uncaught page
// error or console.error in the page (or a worker), except the allow-listed third-party noise below.
// When a test fails, the page's last console lines and failed requests are printed, so a CI log says
// what the page was doing (CI keeps no other artefact).
import { test as base, expect } from '@playwright/test';

/** Console errors that are not ours, each with its reason. Keep it short; add a reason with every entry. */
export const CONSOLE_ALLOW: { pattern: RegExp; reason: string }[] = [
  {
    pattern: /GPU stall due to ReadPixels|GL_CLOSE_PATH_NV|WebGL: INVALID_ENUM|Automatic fallback to software WebGL/i,
    reason: 'SwiftShader (software WebGL in headless Chromium) reports driver notices as console errors',
  },
];

type Guard = { allow: (pattern: RegExp) => void };

const TRAIL_LINES = 30;

export const test = base.extend<{ consoleGuard: Guard }>({
  consoleGuard: [
    async ({ page }, use, testInfo) => {
      const problems: string[] = [];
      const extra: RegExp[] = [];
      const trail: string[] = [];
      const started = Date.now();
      const note = (line: string) => {
        trail.push(`+${((Date.now() - started) / 1000).toFixed(1)} s ${line}`);
        if (trail.length > TRAIL_LINES) trail.shift();
      };
      const allowed = (text: string) => CONSOLE_ALLOW.some((a) => a.pattern.test(text)) || extra.some((p) => p.test(text));
      page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
      page.on('console', (msg) => {
        if (!CONSOLE_ALLOW.some((a) => a.pattern.test(msg.text()))) note(`console.${msg.type()}: ${msg.text().slice(0, 300)}`);
        if (msg.type() === 'error' && !allowed(msg.text())) problems.push(`console.error: ${msg.text()}`);
      });
      page.on('requestfailed', (r) => note(`request failed: ${r.url()} (${r.failure()?.errorText})`));
      page.on('response', (r) => r.status() >= 400 && note(`HTTP ${r.status()}: ${r.url()}`));
      await use({ allow: (pattern) => extra.push(pattern) });
      if (testInfo.status !== testInfo.expectedStatus) {
        const snapshot = await page
          .locator('body')
          .ariaSnapshot({ timeout: 2000 })
          .catch((e: Error) => `(no snapshot: ${e.message})`);
        console.log(`--- ${testInfo.title}: the page at the failure\n${trail.join('\n')}\n--- its accessibility tree\n${snapshot.slice(0, 6000)}\n---`);
      }
      expect(problems, 'the page logged errors').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };
