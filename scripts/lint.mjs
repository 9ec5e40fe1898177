// `npm run lint`: the static gates of `npm test` (scripts/lib/gates.mjs) without the set-up and
// the test suites; exits non-zero if any fails.
import { spawnSync } from 'node:child_process';
import { gates } from './lib/gates.mjs';
import { root } from './setup.mjs';

const failed = [];
for (const gate of gates(root)) {
  console.log(`\n▶ ${gate.name}`);
  const t0 = Date.now();
  const r = spawnSync(gate.cmd, gate.args, { cwd: gate.cwd, stdio: 'inherit' });
  if (r.error) console.error(`could not run ${gate.cmd}: ${r.error.message}`);
  const ok = r.status === 0;
  if (!ok) failed.push(gate.name);
  console.log(`${ok ? '✓' : '✗'} ${gate.name} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
}
console.log(failed.length ? `\nfailed: ${failed.join(', ')}` : '\nall gates pass');
process.exit(failed.length ? 1 : 0);
