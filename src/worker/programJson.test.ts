import { describe, expect, it } from 'vitest';
import { compileProgram } from '../program/compile';
import { twoStateProgram } from '../program/testPrograms';
import { compiledProgramJson } from './programJson';

describe('compiledProgramJson', () => {
  it('is the compiled program as JSON, after an edit too', () => {
    const program = twoStateProgram();
    const compiled = compileProgram(program, { robotHasCollision: true });
    expect(JSON.parse(compiledProgramJson(compiled))).toEqual(JSON.parse(JSON.stringify(compiled)));
    const [on, reach, ...rest] = program.states;
    const edited = compileProgram({ ...program, states: [on, { ...reach, name: 'Reach "far"' }, ...rest], transitions: [] }, { robotHasCollision: true });
    const text = compiledProgramJson(edited);
    expect(JSON.parse(text)).toEqual(JSON.parse(JSON.stringify(edited)));
    expect(JSON.parse(text).states.reach.name).toBe('Reach "far"');
  });
});
