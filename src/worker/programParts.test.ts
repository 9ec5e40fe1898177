import { describe, expect, it } from 'vitest';
import { compileProgram } from '../program/compile';
import { twoStateProgram } from '../program/testPrograms';
import type { CompiledProgram, Program } from '../program/types';
import { allParts, ProgramPartsReader, ProgramPartsWriter } from './programParts';

/** `JSON.stringify(program)` (keys in another order), as a worker holding no parts rebuilds it. */
const compiledProgramJson = (program: CompiledProgram): string => new ProgramPartsReader().read(allParts(program));

const compile = (p: Program) => compileProgram(p, { robotHasCollision: true });
const renamed = (program: Program, name: string): Program => {
  const [on, reach, ...rest] = program.states;
  return { ...program, states: [on, { ...reach, name }, ...rest] };
};

describe('program parts', () => {
  it('rebuild the compiled program as JSON, after an edit too', () => {
    const program = twoStateProgram();
    const compiled = compile(program);
    expect(JSON.parse(compiledProgramJson(compiled))).toEqual(JSON.parse(JSON.stringify(compiled)));
    const edited = compileProgram({ ...renamed(program, 'Reach "far"'), transitions: [] }, { robotHasCollision: true });
    const text = compiledProgramJson(edited);
    expect(JSON.parse(text)).toEqual(JSON.parse(JSON.stringify(edited)));
    expect(JSON.parse(text).states.reach.name).toBe('Reach "far"');
  });

  it('a load after an edit sends only the parts the edit made; the worker rebuilds the whole', () => {
    const [writer, reader] = [new ProgramPartsWriter(), new ProgramPartsReader()];
    const program = twoStateProgram();
    const first = compile(program);
    const load1 = writer.write(first);
    expect(load1.texts).toHaveLength(first.objectives.length + Object.keys(first.states).length + first.transitions.length);
    expect(JSON.parse(reader.read(load1))).toEqual(JSON.parse(JSON.stringify(first)));

    const edited = compile(renamed(program, 'Reach again'));
    const load2 = writer.write(edited);
    // the renamed state and its properties' objectives (compiled again), and the three small baselines
    const sent = load2.texts.map(([, text]) => JSON.parse(text).name);
    const reachProperties = edited.objectives.filter((o) => edited.states.reach.weights[o.name] > 0 && !o.name.startsWith('__')).map((o) => o.name);
    expect(sent.sort()).toEqual(['Reach again', '__baseline_collision', '__baseline_joint_limits', '__baseline_smoothness', ...reachProperties].sort());
    expect(JSON.parse(reader.read(load2))).toEqual(JSON.parse(JSON.stringify(edited)));

    // undo: the first program's state part was dropped by both ends, so it is sent again
    const load3 = writer.write(first);
    expect(load3.texts.map(([, text]) => JSON.parse(text).name)).toContain('Reach');
    expect(load3.texts.length).toBeLessThan(load1.texts.length);
    expect(JSON.parse(reader.read(load3))).toEqual(JSON.parse(JSON.stringify(first)));
  });

  it('a worker that never had a part says so (a restarted worker gets a new writer: every part)', () => {
    const writer = new ProgramPartsWriter();
    const compiled = compile(twoStateProgram());
    writer.write(compiled);
    expect(() => new ProgramPartsReader().read(writer.write(compiled))).toThrow(/never sent/);
    expect(JSON.parse(new ProgramPartsReader().read(new ProgramPartsWriter().write(compiled)))).toEqual(JSON.parse(JSON.stringify(compiled)));
  });
});
