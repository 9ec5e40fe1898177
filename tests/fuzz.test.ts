// The JS fuzz suite through the real wasm build and parseProgram: 1 000 seeded cases per target
// (`npm run fuzz -- --count N` for long runs), each asserting the contract of tests' targets.ts.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { armConfig, fuzzConstruct, fuzzParseProgram, fuzzSolve, fuzzUrdf } from '../scripts/fuzz/targets';
import type { SolveInput, SolverConfig } from '../src/solver/types';
import { loadWasm } from './helpers/wasm';

const CASES = 1000;
const SEED = 20261215;

describe('fuzz: the solver and the program reader keep their contract on hostile input', () => {
  it.each([
    ['solve()', fuzzSolve],
    ['new Solver()', fuzzConstruct],
    ['inspectUrdf()', fuzzUrdf],
  ] as const)(
    '%s',
    async (_, target) => {
      const report = target(await loadWasm(), SEED, CASES);
      expect(report.failures).toEqual([]);
      expect(report.refused).toBeGreaterThan(CASES / 10);
    },
    120_000,
  );

  it('parseProgram()', () => {
    const report = fuzzParseProgram(readFileSync('public/examples/kiosk.brio.json', 'utf8'), SEED, CASES);
    expect(report.failures).toEqual([]);
  });

  it('100 repetitions of each bad call the issue found leave a fresh solver bit-identical', async () => {
    const api = await loadWasm();
    const frames = () => {
      const s = new api.Solver(armConfig());
      const out = [0, 1, 2].map((t) => Array.from(s.solve({ time: t / 60 } as SolveInput).jointValues).join(','));
      s.free();
      return out;
    };
    const before = frames();
    const cyclic: Record<string, unknown> = { type: 'Translation', value: [0, 0, 0] };
    cyclic.self = cyclic;
    let deep: unknown = 1;
    for (let i = 0; i < 100_000; i++) deep = [deep];
    const bad: [string, () => unknown][] = [
      [
        'throwing getter',
        () =>
          s.solve({
            get time() {
              throw new Error('boom');
            },
          } as unknown as SolveInput),
      ],
      [
        'throwing Proxy',
        () =>
          s.solve(
            new Proxy(
              {},
              {
                ownKeys() {
                  throw new Error('trap');
                },
              },
            ) as SolveInput,
          ),
      ],
      ['cyclic goal', () => s.solve({ time: 1, goals: { reach: cyclic } } as unknown as SolveInput)],
      ['deep input', () => s.solve({ time: 1, goals: deep } as unknown as SolveInput)],
      ['deep URDF', () => api.inspectUrdf(`<robot name="r">${'<a>'.repeat(3000)}${'</a>'.repeat(3000)}</robot>`)],
      ['100 000-deep XML', () => api.inspectUrdf(`<robot>${'<a>'.repeat(100_000)}`)],
      ['deep config', () => new api.Solver({ ...armConfig(), objectives: deep } as unknown as SolverConfig)],
    ];
    const s = new api.Solver(armConfig());
    for (const [what, call] of bad) {
      for (let i = 0; i < 100; i++) {
        let thrown: unknown = null;
        try {
          call();
        } catch (e) {
          thrown = e;
        }
        expect(thrown, what).toBeInstanceOf(Error);
        expect(['invalidInput', 'tooLarge', 'invalidUrdf'], `${what}: ${(thrown as Error).message}`).toContain((thrown as Error).name);
      }
    }
    expect(s.objectiveNames()).toContain('reach');
    s.free();
    expect(frames()).toEqual(before);
  }, 120_000);
});
