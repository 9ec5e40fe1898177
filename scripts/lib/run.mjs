// Small helpers for the set-up and test scripts: run a command, print steps, fail clearly.
import { spawnSync } from 'node:child_process';

export class StepError extends Error {}

/** Runs a command, streaming its output. Throws a StepError naming the command if it fails. */
export function run(cmd, args, opts = {}) {
  const r = spawnSync(cmd, args, { stdio: opts.capture ? 'pipe' : 'inherit', encoding: 'utf8', ...opts });
  if (r.error) throw new StepError(`could not run ${cmd}: ${r.error.message}`);
  if (r.status !== 0 && !opts.allowFailure) {
    const tail = opts.capture ? `\n${(r.stderr || r.stdout || '').trim().split('\n').slice(-15).join('\n')}` : '';
    throw new StepError(`\`${[cmd, ...args].join(' ')}\` exited with code ${r.status}${tail}`);
  }
  return r;
}

/** Output of a command, or null if it cannot run or fails. */
export function probe(cmd, args) {
  const r = spawnSync(cmd, args, { encoding: 'utf8' });
  return r.status === 0 ? r.stdout.trim() : null;
}

/** Runs one named set-up step, printing what it does and, on failure, which step failed and why. */
export async function step(name, fn) {
  const t0 = Date.now();
  console.log(`\n▶ ${name}`);
  try {
    const note = await fn();
    console.log(`✓ ${name}${note ? `: ${note}` : ''} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
  } catch (e) {
    console.error(`✗ ${name} failed: ${e instanceof Error ? e.message : e}`);
    process.exit(1);
  }
}
