import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from './scripts/lib/chromium.mjs';

// Two servers: the production preview (every spec) and the dev server started by the same code path
// as `npm start` (scripts/start.mjs; the smoke spec), so what the README starts is what the tests start.
// Ports can be moved (BRIO_PREVIEW_PORT, BRIO_DEV_PORT) to run two checkouts side by side.
const previewPort = Number(process.env.BRIO_PREVIEW_PORT ?? 4173);
const devPort = Number(process.env.BRIO_DEV_PORT ?? 5183);

export default defineConfig({
  testDir: 'e2e',
  outputDir: 'test-results/playwright',
  timeout: 60_000,
  expect: { timeout: 15_000 },
  workers: 1,
  reporter: [['list']],
  use: {
    browserName: 'chromium',
    headless: true,
    viewport: { width: 1280, height: 760 },
    screenshot: 'only-on-failure',
    launchOptions: {
      executablePath: CHROMIUM_PATH,
      args: CHROMIUM_ARGS,
    },
  },
  projects: [
    { name: 'preview', use: { baseURL: `http://127.0.0.1:${previewPort}` } },
    { name: 'dev', testMatch: /smoke\.spec\.ts$/, use: { baseURL: `http://127.0.0.1:${devPort}` } },
  ],
  webServer: [
    {
      command: `node node_modules/vite/bin/vite.js preview --host 127.0.0.1 --port ${previewPort} --strictPort`,
      url: `http://127.0.0.1:${previewPort}`,
      reuseExistingServer: !process.env.CI,
      timeout: 30_000,
    },
    {
      // `npm start` itself: its set-up (every step already done: seconds), then the Vite dev server.
      command: 'node scripts/start.mjs',
      env: { PORT: String(devPort) },
      url: `http://127.0.0.1:${devPort}`,
      reuseExistingServer: !process.env.CI,
      timeout: 120_000,
    },
  ],
});
