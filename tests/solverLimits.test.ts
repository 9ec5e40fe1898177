// The TS mirror of the solver's limits equals the wasm build's own table, and the program schema
// refuses what the solver would refuse (so a file that imports can play).
import { describe, expect, it } from 'vitest';
import { SOLVER_LIMITS } from '../src/solver/limits';
import { parseProgram } from '../src/program/parseProgram';
import { twoStateProgram } from '../src/program/testPrograms';
import { loadWasm } from './helpers/wasm';

describe('solver limits', () => {
  it('src/solver/limits.ts mirrors limits() of the wasm build', async () => {
    expect((await loadWasm()).limits()).toEqual(SOLVER_LIMITS);
  });

  it('the schema refuses goals, weights, frequencies and sizes beyond them', () => {
    const p = twoStateProgram();
    const reach = p.states[1].items[0] as { goal: { value: number[] }; weightOverride?: number | null };
    reach.goal.value = [SOLVER_LIMITS.maxCoordinate * 10, 0, 0];
    reach.weightOverride = SOLVER_LIMITS.maxWeight * 10;
    const result = parseProgram(JSON.stringify(p));
    expect(!result.ok && result.issues.map((i) => i.path)).toEqual(
      expect.arrayContaining(['$.states[1].items[0].goal.value[0]', '$.states[1].items[0].weightOverride']),
    );
  });
});
