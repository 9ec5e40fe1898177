import { describe, expect, it } from 'vitest';
import { BASELINE, CompileError, compileProgram, urdfHasCollision } from './compile';
import { twoStateProgram } from './testPrograms';
import { inferWeights } from './weights';

describe('compileProgram', () => {
  it('makes one objective per property named by its id, after the baselines', () => {
    const c = compileProgram(twoStateProgram());
    expect(c.objectives.map((o) => o.name)).toEqual([BASELINE.jointLimits.name, BASELINE.smoothness.name, 'reach-hand', 'reach-level', 'rest-elbow']);
    expect(c.objectives[2]).toEqual({
      kind: 'PositionMatch',
      link: 'panda_hand',
      name: 'reach-hand',
      weight: 0,
      goal: { type: 'Translation', value: [0.4, 0, 0.5] },
    });
    expect(c.initialStateId).toBe('on');
    expect(c.seed).toBe(3);
  });

  it('gives each state the baselines’ weights and its own properties’ (inferred); others are absent, i.e. 0', () => {
    const p = twoStateProgram();
    const c = compileProgram(p);
    const baselines = [BASELINE.jointLimits.name, BASELINE.smoothness.name];
    expect(Object.keys(c.states.on.weights).sort()).toEqual(baselines.sort());
    expect(c.states.on.weights).toEqual({ [BASELINE.smoothness.name]: 10, [BASELINE.jointLimits.name]: 10 });
    expect(Object.keys(c.states.reach.weights).sort()).toEqual([...baselines, 'reach-hand', 'reach-level'].sort());
    expect(c.states.reach.weights['reach-hand']).toBeCloseTo(inferWeights(p.states[1].items)['reach-hand']);
    expect(c.states.reach.weights['reach-level']).toBeCloseTo(50 * Math.exp(-1 / 2) * 5);
    expect(c.states.reach.weights).not.toHaveProperty('rest-elbow');
    expect(c.states.rest.weights['rest-elbow']).toBe(50);
  });

  it('keeps a state’s size its own: 200 states of 10 properties give 12 weights each (the compile grows with the program, not its square)', () => {
    const p = twoStateProgram();
    const template = p.states[2];
    const states = Array.from({ length: 200 }, (_, n) => ({
      ...template,
      id: `s${n}`,
      items: Array.from({ length: 10 }, (_, k) => ({
        ...(template.items[0] as Extract<(typeof template.items)[number], { type: 'property' }>),
        id: `p${n}-${k}`,
      })),
    }));
    const big = { ...p, states: [p.states[0], ...states] };
    const c = compileProgram(big);
    expect(c.objectives).toHaveLength(2 + 2000 + p.states[0].items.length);
    expect(Object.keys(c.states.s7.weights)).toHaveLength(12);
  });

  it('mutes to 0 and lets overrides win', () => {
    const p = twoStateProgram();
    const [hand, group] = p.states[1].items;
    if (hand.type !== 'property' || group.type !== 'group') throw new Error('fixture changed');
    hand.weightOverride = 12;
    group.muted = true;
    const c = compileProgram(p);
    expect(c.states.reach.weights['reach-hand']).toBe(12);
    expect(c.states.reach.weights['reach-level']).toBe(0);
  });

  it('carries each state’s goals with quaternions normalised', () => {
    const c = compileProgram(twoStateProgram());
    expect(c.states.reach.goals).toEqual({
      'reach-hand': { type: 'Translation', value: [0.4, 0, 0.5] },
      'reach-level': { type: 'Rotation', value: [0, 0, 0, 1] },
    });
    expect(c.states.rest.goals).toEqual({ 'rest-elbow': { type: 'Scalar', value: -2 } });
    expect(c.objectives.find((o) => o.name === 'reach-level')?.goal).toEqual({ type: 'Rotation', value: [0, 0, 0, 1] });
  });

  it('adds collision avoidance when the environment or the robot has shapes, and passes shapes on', () => {
    const p = twoStateProgram();
    expect(compileProgram(p).objectives.some((o) => o.name === BASELINE.collision.name)).toBe(false);
    expect(compileProgram(p, { robotHasCollision: true }).objectives.some((o) => o.name === BASELINE.collision.name)).toBe(true);
    p.environment = [{ name: 'table', frame: 'world', pose: { translation: [0.5, 0, 0], rotation: [0, 0, 0, 1] }, type: 'Box', size: [1, 1, 0.1] }];
    const c = compileProgram(p);
    expect(c.shapes).toEqual(p.environment);
    expect(c.states.reach.weights[BASELINE.collision.name]).toBe(20);
    expect(urdfHasCollision('<robot><link name="a"><collision><geometry/></collision></link></robot>')).toBe(true);
    expect(urdfHasCollision('<robot><link name="a"/></robot>')).toBe(false);
  });

  it('refuses a program without Power On and reserved ids', () => {
    const p = twoStateProgram();
    expect(() => compileProgram({ ...p, states: p.states.filter((s) => s.kind !== 'powerOn') })).toThrow(CompileError);
    const hand = p.states[1].items[0];
    hand.id = '__sneaky';
    expect(() => compileProgram(p)).toThrow(/reserved/);
  });

  it('recompiles only the states an edit changed, and gives what a fresh compile gives', () => {
    const p = twoStateProgram();
    const first = compileProgram(p);
    const [on, reach, ...rest] = p.states;
    const renamed = { ...p, states: [on, { ...reach, name: 'Reach far' }, ...rest] };
    const second = compileProgram(renamed);
    expect(second.states.on).toBe(first.states.on); // untouched: the same object
    expect(second.states.reach).not.toBe(first.states.reach);
    expect(second.states.reach.name).toBe('Reach far');
    expect(JSON.parse(JSON.stringify(second))).toEqual(JSON.parse(JSON.stringify(compileProgram(structuredClone(renamed)))));
    // other baseline weights (an environment brings collision avoidance) recompile every state
    const withCollision = compileProgram(renamed, { robotHasCollision: true });
    expect(withCollision.states.on).not.toBe(second.states.on);
    expect(withCollision.states.on.weights).toHaveProperty(BASELINE.collision.name, 20);
  });
});
