// `npm test`: set up (with Chromium), then run every suite and print one line `N passed, N failed`.
// Suites: the static gates (ESLint, Prettier, rustfmt, clippy: one pass or fail each), cargo test
// (solver workspace), pytest (the Python package in .venv), type check, vitest (real wasm in Node),
// vite build, Playwright end-to-end in Debian Chromium against `vite preview`.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { gates } from './lib/gates.mjs';
import { venvPython } from './lib/python.mjs';
import { root, setup } from './setup.mjs';

await setup({ withBrowser: true, withPython: true, withRobotLink: true });

const results = [];
const reports = join(root, 'test-results', 'reports');
rmSync(reports, { recursive: true, force: true });
mkdirSync(reports, { recursive: true });
const env = { ...process.env, NO_COLOR: '1', FORCE_COLOR: '0', PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' };

function suite(name, cmd, args, count, cwd = root, extraEnv = {}) {
  console.log(`\n▶ ${name}: ${cmd} ${args.join(' ')}`);
  const t0 = Date.now();
  const r = spawnSync(cmd, args, { cwd, env: { ...env, ...extraEnv }, stdio: ['ignore', 'pipe', 'pipe'], encoding: 'utf8', maxBuffer: 256 * 1024 * 1024 });
  process.stdout.write(r.stdout ?? '');
  process.stderr.write(r.stderr ?? '');
  let { passed, failed } = count(r);
  if (r.status !== 0 && failed === 0) failed = 1; // the runner itself failed (compile error, crash)
  const secs = ((Date.now() - t0) / 1000).toFixed(1);
  console.log(`${failed ? '✗' : '✓'} ${name}: ${passed} passed, ${failed} failed (${secs} s)`);
  results.push({ name, passed, failed });
}

const cargoCount = (r) => {
  let passed = 0,
    failed = 0;
  for (const m of `${r.stdout}\n${r.stderr}`.matchAll(/test result: \w+\. (\d+) passed; (\d+) failed/g)) {
    passed += Number(m[1]);
    failed += Number(m[2]);
  }
  return { passed, failed };
};
const single = (r) => (r.status === 0 ? { passed: 1, failed: 0 } : { passed: 0, failed: 1 });
const jsonCount = (file, read) => () => {
  if (!existsSync(file)) return { passed: 0, failed: 0 };
  return read(JSON.parse(readFileSync(file, 'utf8')));
};

/** pytest's JUnit report: its first <testsuite> tag carries the counts. */
const pytestCount = (file) => () => {
  if (!existsSync(file)) return { passed: 0, failed: 0 };
  const tag = /<testsuite\b[^>]*>/.exec(readFileSync(file, 'utf8'))?.[0] ?? '';
  const n = (attr) => Number(new RegExp(`\\b${attr}="(\\d+)"`).exec(tag)?.[1] ?? 0);
  return { passed: n('tests') - n('failures') - n('errors') - n('skipped'), failed: n('failures') + n('errors') };
};

const bin = (name) => join(root, 'node_modules', '.bin', name);
for (const gate of gates(root)) suite(gate.name, gate.cmd, gate.args, single, gate.cwd);
// brio-py has no Rust tests (pytest runs it, built by maturin); compiling it here would only cost time.
suite('cargo test', 'cargo', ['test', '--workspace', '--exclude', 'brio-py', '--color', 'never'], cargoCount, join(root, 'solver-wasm'));
const pytestXml = join(reports, 'pytest.xml');
suite('pytest', venvPython(root), ['-m', 'pytest', 'python/tests', '-q', '-p', 'no:cacheprovider', `--junitxml=${pytestXml}`], pytestCount(pytestXml));
suite('type check', bin('tsc'), ['-p', '.'], single);
const vitestJson = join(reports, 'vitest.json');
suite(
  'vitest',
  bin('vitest'),
  ['run', '--reporter=default', '--reporter=json', `--outputFile.json=${vitestJson}`],
  jsonCount(vitestJson, (j) => ({ passed: j.numPassedTests, failed: j.numFailedTests })),
);
// The robot link's 30 s real-time run (publish interval p99 jitter ≤ 5 ms) alone, so that no other
// suite shares the two cores with it.
const soakJson = join(reports, 'link-soak.json');
suite(
  'robot link soak (30 s real time)',
  bin('vitest'),
  ['run', 'tests/robotLink.test.ts', '-t', 'soak', '--reporter=default', '--reporter=json', `--outputFile.json=${soakJson}`],
  jsonCount(soakJson, (j) => ({ passed: j.numPassedTests, failed: j.numFailedTests })),
  root,
  { BRIO_LINK_SOAK: '1' },
);
suite('vite build', bin('vite'), ['build'], single);
const pwJson = join(reports, 'playwright.json');
env.PLAYWRIGHT_JSON_OUTPUT_NAME = pwJson;
suite(
  'playwright',
  bin('playwright'),
  ['test', '--reporter=list,json'],
  jsonCount(pwJson, (j) => ({ passed: j.stats.expected + j.stats.flaky, failed: j.stats.unexpected })),
);

const passed = results.reduce((s, r) => s + r.passed, 0);
const failed = results.reduce((s, r) => s + r.failed, 0);
console.log('\n' + results.map((r) => `  ${r.name}: ${r.passed} passed, ${r.failed} failed`).join('\n'));
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
