// `npm test`: set up (with Chromium), then run every suite and print one line `N passed, N failed`.
// The Rust test build and clippy compile while the set-up runs (see below); the other suites run
// one at a time after it, so timing-sensitive ones (the robot link, Playwright) have the cores.
// Suites: the static gates (ESLint, Prettier, rustfmt, clippy: one pass or fail each), cargo test
// (solver workspace), pytest (the Python package in .venv), type check, vitest (real wasm in Node),
// vite build, Playwright end-to-end in Debian Chromium against `vite preview`.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, openSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { gates } from './lib/gates.mjs';
import { venvPython } from './lib/python.mjs';
import { root, setupChains, setupToolchain } from './setup.mjs';

const results = [];
const reports = join(root, 'test-results', 'reports');
rmSync(reports, { recursive: true, force: true });
mkdirSync(reports, { recursive: true });
const env = { ...process.env, NO_COLOR: '1', FORCE_COLOR: '0', PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' };

/** One suite's lines and its result, in the order the suites are listed. */
function report(name, r, count, secs) {
  console.log(`\n▶ ${name}`);
  process.stdout.write(r.stdout ?? '');
  process.stderr.write(r.stderr ?? '');
  let { passed, failed } = count(r);
  if (r.status !== 0 && failed === 0) failed = 1; // the runner itself failed (compile error, crash)
  console.log(`${failed ? '✗' : '✓'} ${name}: ${passed} passed, ${failed} failed (${secs} s)`);
  results.push({ name, passed, failed });
}

const options = (cwd, extraEnv) => ({ cwd, env: { ...env, ...extraEnv }, stdio: ['ignore', 'pipe', 'pipe'] });

function suite(name, cmd, args, count, cwd = root, extraEnv = {}) {
  const t0 = Date.now();
  const r = spawnSync(cmd, args, { ...options(cwd, extraEnv), encoding: 'utf8', maxBuffer: 256 * 1024 * 1024 });
  report(name, r, count, ((Date.now() - t0) / 1000).toFixed(1));
}

/**
 * Starts a command now; resolves with { status, stdout, stderr, secs } when it ends. Its output goes
 * to files (test-results/reports/<name>.out|.err), so it never waits on a full pipe while this
 * process runs a suite synchronously.
 */
function started(name, cmd, args, cwd = root, extraEnv = {}) {
  const t0 = Date.now();
  const file = (ext) => join(reports, `${name.replace(/\W+/g, '-')}.${ext}`);
  const child = spawn(cmd, args, { ...options(cwd, extraEnv), stdio: ['ignore', openSync(file('out'), 'w'), openSync(file('err'), 'w')] });
  return new Promise((resolve) => {
    const secs = () => ((Date.now() - t0) / 1000).toFixed(1);
    child.on('error', (e) => resolve({ status: 1, stdout: '', stderr: `could not run ${cmd}: ${e.message}\n`, secs: secs() }));
    child.on('close', (status) => resolve({ status, stdout: readFileSync(file('out'), 'utf8'), stderr: readFileSync(file('err'), 'utf8'), secs: secs() }));
  });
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
const solver = join(root, 'solver-wasm');
// The Rust work needs only the toolchain: the test build, then clippy (in the same target folder:
// they share the proc macros and build scripts), compile while the set-up's chains build the solver
// and the Python package and download the rest; every build ends in a stretch on one core, so
// together they keep both busy. The tests run once the robot data is in.
await setupToolchain();
const allGates = gates(root);
const clippyGate = allGates.find((g) => g.name === 'cargo clippy');
// brio-py has no Rust tests (pytest runs it, built by maturin); the examples are clippy's to check.
const cargoTest = ['test', '--workspace', '--exclude', 'brio-py', '--color', 'never'];
const testBuild = started('test build', 'cargo', [...cargoTest, '--lib', '--bins', '--tests', '--no-run'], solver);
const clippy = testBuild.then(() => started(clippyGate.name, clippyGate.cmd, clippyGate.args, clippyGate.cwd));
await setupChains({ withBrowser: true, withPython: true, withRobotLink: true });
for (const gate of allGates.filter((g) => g !== clippyGate)) suite(gate.name, gate.cmd, gate.args, single, gate.cwd);
const clippyRun = await clippy;
report(clippyGate.name, clippyRun, single, clippyRun.secs);
console.log(`\n(the test build took ${(await testBuild).secs} s; a failure in it shows again below)`);
suite('cargo test', 'cargo', [...cargoTest, '--lib', '--bins', '--tests'], cargoCount, solver);
suite('cargo test (doc examples)', 'cargo', [...cargoTest, '--doc'], cargoCount, solver);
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
