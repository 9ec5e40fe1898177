// Runs the README's "Using the solver directly" example as written, against the real wasm build.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadWasm } from './helpers/wasm';

const root = new URL('../', import.meta.url);

function readmeExample(): string {
  const readme = readFileSync(new URL('README.md', root), 'utf8');
  const section = readme.slice(readme.indexOf('## Using the solver directly'));
  const code = /```ts\n([\s\S]*?)```/.exec(section)?.[1];
  if (!code) throw new Error('README has no ts example in "Using the solver directly"');
  return code;
}

describe('the README solver example', () => {
  it('runs as written and reaches the target above the table', async () => {
    const wasm = await loadWasm();
    // The module lines (import, init) are provided here: the same package, already initialised.
    const body = readmeExample()
      .split('\n')
      .filter((l) => !l.startsWith('import ') && !l.startsWith('await init('))
      .join('\n');
    const logged: unknown[][] = [];
    const run = new Function('Solver', 'readFileSync', 'console', `${body}\nreturn { state, hand, table };`);
    const cwdRead = (p: string, enc: 'utf8') => readFileSync(new URL(p, root), enc);
    const { state, hand, table } = run(wasm.Solver, cwdRead, { log: (...a: unknown[]) => logged.push(a) });
    expect(state.converged || state.iterations > 0).toBe(true);
    expect(Math.hypot(hand[0] - 0.45, hand[2] - 0.4)).toBeLessThan(0.02);
    expect(table.distance).toBeGreaterThan(0);
    expect(state.proximity.some((p: { shape2: string }) => p.shape2 === 'post')).toBe(true);
    expect(logged[0][0]).toBe('wrongGoalType');
  });
});
