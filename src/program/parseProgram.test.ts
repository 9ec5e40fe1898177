import { describe, expect, it } from 'vitest';
import { parseProgram, parseProgramValue } from './parseProgram';
import { SOLVER_LIMITS } from '../solver/limits';
import { BASELINE } from './compile';
import { twoStateProgram } from './testPrograms';

const text = (v: unknown) => JSON.stringify(v);

/** Writes `value` at `path` (`states[1].items[0].goal`) inside `target`: a program broken on purpose has no type. */
function setAt(target: unknown, path: string, value: unknown) {
  const keys = path.match(/[^.[\]]+/g)!;
  let node = target as Record<string, unknown>;
  for (const key of keys.slice(0, -1)) node = node[key] as Record<string, unknown>;
  node[keys.at(-1)!] = value;
}

describe('parseProgram (import)', () => {
  it('accepts a valid program unchanged', () => {
    const program = twoStateProgram();
    const result = parseProgram(text(program));
    expect(result).toEqual({ ok: true, program, migratedFrom: null });
  });

  it('reports bad JSON, a wrong format and a newer version plainly', () => {
    const bad = parseProgram('{"format": ');
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.issues[0]).toMatchObject({ path: '$', message: expect.stringContaining('not valid JSON') });
    expect(parseProgramValue([])).toEqual({ ok: false, issues: [{ path: '$', message: 'a program file holds one JSON object' }] });
    const wrong = parseProgramValue({ format: 'lively' });
    expect(!wrong.ok && wrong.issues[0].path).toBe('$.format');
    const newer = parseProgramValue({ ...twoStateProgram(), version: 9 });
    expect(!newer.ok && newer.issues[0].message).toContain('newer Brio');
  });

  it('reports every problem with its JSON path and reason', () => {
    const p = twoStateProgram();
    setAt(p, 'states[1].items[0].goal.value[1]', 'x');
    setAt(p, 'states[1].items[1].items[0].goal', { type: 'Scalar', value: 1 });
    setAt(p, 'transitions[0].trigger.seconds', 0);
    setAt(p, 'transitions[1].to', 'nowhere');
    setAt(p, 'states[2].items[0].behavior.joint', '');
    const result = parseProgram(text(p));
    expect(result.ok).toBe(false);
    if (result.ok) return;
    const byPath = Object.fromEntries(result.issues.map((i) => [i.path, i.message]));
    expect(byPath['$.states[1].items[0].goal.value[1]']).toMatch(/expected number/);
    expect(byPath['$.transitions[0].trigger.seconds']).toMatch(/>0/);
    expect(byPath['$.states[2].items[0].behavior.joint']).toBe('must not be empty');
    // structural checks run once the shape is right: fix the type errors and look again
    setAt(p, 'states[1].items[0].goal.value[1]', 0);
    setAt(p, 'transitions[0].trigger.seconds', 1);
    setAt(p, 'states[2].items[0].behavior.joint', 'panda_joint4');
    const second = parseProgram(text(p));
    expect(!second.ok && second.issues).toEqual([
      { path: '$.states[1].items[1].items[0].goal.type', message: 'OrientationMatch takes a Rotation goal, not Scalar' },
      { path: '$.transitions[1].to', message: 'no state with id "nowhere"' },
    ]);
  });

  it('refuses duplicate ids, a second Power On, and unknown fields', () => {
    const p = twoStateProgram();
    setAt(p, 'states[2].id', 'reach');
    setAt(p, 'states[3].kind', 'powerOn');
    const r = parseProgram(text(p));
    expect(!r.ok && r.issues.map((i) => i.message)).toEqual([
      'duplicate state id "reach"',
      'a program needs exactly one Power On state (found 2)',
      'no state with id "rest"',
      'no state with id "rest"',
    ]);
    const extra = parseProgram(text({ ...twoStateProgram(), colour: 'red' }));
    expect(!extra.ok && extra.issues[0]).toMatchObject({ path: '$', message: expect.stringContaining('colour') });
  });

  it('refuses a zero quaternion and a negative size', () => {
    const p = twoStateProgram();
    setAt(p, 'states[1].items[1].items[0].goal.value', [0, 0, 0, 0]);
    p.environment = [{ name: 'box', frame: 'world', pose: { translation: [0, 0, 0], rotation: [0, 0, 0, 1] }, type: 'Box', size: [1, -1, 1] }];
    const r = parseProgram(text(p));
    expect(!r.ok && r.issues.map((i) => i.path)).toEqual(['$.environment[0].size[1]', '$.states[1].items[1].items[0].goal.value']);
  });

  it('lists type errors and structural problems together, in one pass', () => {
    const p = twoStateProgram();
    setAt(p, 'states[1].items[0].goal', { type: 'Translation', value: [0.4, 'x', 0.5] });
    setAt(p, 'transitions[0].to', 'nowhere');
    setAt(p, 'states[3].kind', 'powerOn');
    const result = parseProgram(text(p));
    expect(result.ok).toBe(false);
    const found = !result.ok ? result.issues.map((i) => `${i.path}: ${i.message}`) : [];
    expect(found).toEqual(
      expect.arrayContaining([
        expect.stringMatching(/^\$\.states\[1\]\.items\[0\]\.goal\.value\[1\]: /),
        '$.transitions[0].to: no state with id "nowhere"',
        '$.states: a program needs exactly one Power On state (found 2)',
      ]),
    );
  });

  it('never throws and never echoes a large input; reserved ids are refused', () => {
    const deep = parseProgram(`{"format":"brio-program","version":${'['.repeat(1_000_000)}1${']'.repeat(1_000_000)}}`);
    expect(!deep.ok && deep.issues[0].message).toMatch(/nested more than 64 levels/);
    const huge = parseProgramValue({ format: 'x'.repeat(50_000_000) });
    expect(!huge.ok && huge.issues[0].message.length).toBeLessThan(300);
    const p = twoStateProgram();
    p.states[1].id = '__proto__';
    const reserved = parseProgram(text(p));
    expect(!reserved.ok && reserved.issues.map((i) => i.path)).toContain('$.states[1].id');
  });

  it('refuses a program with more properties than the solver takes objectives, and accepts one at the limit', () => {
    const p = twoStateProgram();
    const rest = p.states[2];
    const template = rest.items[0];
    const withProperties = (n: number) => ({
      ...p,
      states: [p.states[0], { ...rest, items: Array.from({ length: n }, (_, k) => ({ ...template, id: `p${k}` })) }],
      transitions: [],
    });
    const most = SOLVER_LIMITS.maxObjectives - Object.keys(BASELINE).length;
    expect(parseProgram(text(withProperties(most))).ok).toBe(true);
    const over = parseProgram(text(withProperties(most + 1)));
    expect(!over.ok && over.issues.map((i) => `${i.path}: ${i.message}`)).toContain(
      `$.states: the program has ${most + 1} properties; the solver takes at most ${most} (one objective each, besides its own 3)`,
    );
  });
});
