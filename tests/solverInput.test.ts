// Every bad input to the wasm solver is a typed error that says where: the JS→Rust conversion
// names the field path, the solver's own checks name the objective or field, URDF errors the line.
import { describe, expect, it } from 'vitest';
import type { SolveInput, SolverConfig } from '../src/solver/types';
import { armConfig, ARM_URDF } from '../scripts/fuzz/targets';
import { loadWasm } from './helpers/wasm';

const thrown = (f: () => unknown) => {
  try {
    f();
  } catch (e) {
    return `${(e as Error).name}: ${(e as Error).message}`;
  }
  return 'accepted';
};

describe('located input errors', () => {
  it('solve() names the field', async () => {
    const api = await loadWasm();
    const s = new api.Solver(armConfig());
    const cyclic: Record<string, unknown> = { type: 'Translation' };
    cyclic.self = cyclic;
    const solve = (input: unknown) => thrown(() => s.solve(input as SolveInput));
    expect(solve({ time: 1, goals: { reach: { type: 'Translation', value: [0, 'x', 0] } } })).toBe(
      'invalidInput: solve input goals.reach.value[1]: invalid type: string "x", expected f64',
    );
    // A field the goal's type does not have is refused, not dropped.
    expect(solve({ time: 1, goals: { reach: { type: 'Translation', value: [0, 0, 0], extra: 1 } } })).toBe(
      'invalidInput: solve input goals.reach.extra: unknown field `extra`, expected `value`',
    );
    expect(solve({ time: 1, weights: { reach: NaN } })).toBe('invalidNumber: solve input: weights.reach is NaN, not a finite number');
    expect(
      solve({
        get time() {
          throw new Error('boom');
        },
      }),
    ).toBe('invalidInput: solve input: time could not be read: boom');
    expect(solve({ time: 1, goals: { reach: cyclic } })).toBe('invalidInput: solve input: goals.reach.self contains itself (a cycle)');
    expect(solve({ time: 1e308 })).toBe('invalidNumber: invalid number for time: 1e+308 is outside ±1e+9');
    expect(solve({ time: 1, goals: { nope: { type: 'Scalar', value: 1 } } })).toMatch(/^unknownObjective: unknown objective 'nope'/);
    expect(solve({ time: 1, goals: { ['x'.repeat(100_000)]: { type: 'Scalar', value: 1 } } }).length).toBeLessThan(1000);
    s.free();
  });

  it('new Solver() names the objective and field; URDF errors name the line', async () => {
    const api = await loadWasm();
    const make = (config: unknown) => thrown(() => new api.Solver(config as SolverConfig));
    const base = armConfig();
    const [reach, turn] = base.objectives ?? [];
    expect(make({ ...base, rootBounds: Array(7).fill({ value: 0, delta: 0 }) })).toBe(
      'invalidInput: solver config rootBounds: has more elements than it takes',
    );
    expect(make({ ...base, objectives: [{ ...reach, goal: { type: 'Translation', value: [0, 0] } }] })).toBe(
      'invalidInput: solver config objectives[0].goal.value: invalid length 2, expected an array of length 3',
    );
    expect(make({ ...base, objectives: [reach, { ...turn, weight: 'x' }] })).toBe(
      'invalidInput: solver config objectives[1].weight: invalid type: string "x", expected f64',
    );
    const urdf = (text: string) => thrown(() => api.inspectUrdf(text));
    expect(urdf(ARM_URDF.replace('<axis xyz="0 0 1"/>', '<axis xyz="1e308 1e308 1e308"/>'))).toBe(
      "invalidUrdf: invalid URDF: line 5: joint 'j1' has a zero or invalid axis",
    );
    expect(urdf(ARM_URDF.replace('name="j2"', 'name="j1"'))).toBe("invalidUrdf: invalid URDF: line 6: joint 'j1' is defined twice (first on line 5)");
    expect(urdf(ARM_URDF.replace('lower="-2" upper="2"', 'lower="1e309" upper="1e310"'))).toMatch(
      /^invalidUrdf: invalid URDF: line 5: joint 'j1' has limits \[inf, inf\]/,
    );
    expect(urdf(`<robot name="r">${'<a>'.repeat(3000)}${'</a>'.repeat(3000)}</robot>`)).toMatch(
      /^tooLarge: the XML nesting depth \(line 1\) is too large: 33, the limit is 32/,
    );
    const mimic = ARM_URDF.replace('<joint name="j3" type="continuous">', '<joint name="j3" type="continuous"><mimic joint="j2" multiplier="1e200"/>');
    expect(urdf(mimic)).toMatch(/^invalidUrdf: invalid URDF: mimic joint 'j3' follows its master with multiplier 1e\+200/);
  });
});
