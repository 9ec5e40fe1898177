import { describe, expect, it } from 'vitest';
import type { RobotInfo } from '../solver/types';
import { twoStateProgram } from './testPrograms';
import { sameTransition, validateProgram } from './validate';

const panda: RobotInfo = {
  name: 'panda',
  rootLink: 'panda_link0',
  links: ['panda_link0', 'panda_hand'],
  joints: [
    { name: 'panda_joint4', kind: 'revolute', parent: 'a', child: 'b', lower: -3, upper: 0, maxVelocity: 2, actuated: true, mimics: null },
    { name: 'panda_hand_joint', kind: 'fixed', parent: 'b', child: 'panda_hand', lower: null, upper: null, maxVelocity: null, actuated: false, mimics: null },
  ],
  jointNames: ['panda_joint4'],
};

const codes = (issues: ReturnType<typeof validateProgram>) => issues.map((i) => i.code);

describe('validateProgram', () => {
  it('finds nothing wrong with a sound program', () => {
    expect(validateProgram(twoStateProgram(), panda)).toEqual([]);
  });

  it('flags links and joints the robot lacks (fixed joints too), pointing at the property', () => {
    const p = twoStateProgram();
    p.states[1].items[0] = { ...p.states[1].items[0], behavior: { kind: 'PositionMatch', link: 'tool0' } } as never;
    p.states[2].items[0] = { ...p.states[2].items[0], behavior: { kind: 'JointMatch', joint: 'panda_hand_joint' } } as never;
    const issues = validateProgram(p, panda);
    expect(issues).toEqual([
      expect.objectContaining({
        code: 'unknownLink',
        target: { kind: 'item', stateId: 'reach', itemId: 'reach-hand' },
        message: expect.stringContaining('no link “tool0”'),
      }),
      expect.objectContaining({ code: 'unknownJoint', target: { kind: 'item', stateId: 'rest', itemId: 'rest-elbow' } }),
    ]);
    expect(validateProgram(p, null)).toEqual([]);
    // a preset's name, not the URDF's internal one
    expect(validateProgram(p, { ...panda, name: 'JulietteY20MP' }, 'Pepper')[0].message).toBe('“Hand” in Reach: Pepper has no link “tool0”');
    expect(validateProgram(p, { ...panda, name: 'JulietteY20MP' })[0].message).toContain('JulietteY20MP has no link');
  });

  it('flags unreachable states (Power Off too), dead ends and empty states', () => {
    const p = twoStateProgram();
    p.transitions = p.transitions.filter((t) => t.id !== 't4' && t.id !== 't3');
    p.states.push({ id: 'lonely', name: 'Lonely', kind: 'state', position: { x: 0, y: 0 }, items: [] });
    const issues = validateProgram(p, panda);
    expect(issues.map((i) => [i.code, i.target])).toEqual([
      ['deadEnd', { kind: 'state', stateId: 'rest' }],
      ['unreachable', { kind: 'state', stateId: 'off' }],
      ['unreachable', { kind: 'state', stateId: 'lonely' }],
      ['deadEnd', { kind: 'state', stateId: 'lonely' }],
      ['emptyState', { kind: 'state', stateId: 'lonely' }],
    ]);
  });

  it('flags bad numbers at the item or transition that holds them', () => {
    const p = twoStateProgram();
    const elbow = p.states[2].items[0];
    if (elbow.type !== 'property') throw new Error('fixture changed');
    elbow.goal = { type: 'Scalar', value: Number.NaN };
    p.transitions[2].trigger = { type: 'timer', seconds: -1 };
    p.transitions[0].blend = -0.5;
    const issues = validateProgram(p, panda).filter((i) => i.code === 'invalidValue');
    expect(issues.map((i) => i.target)).toEqual([
      { kind: 'item', stateId: 'rest', itemId: 'rest-elbow' },
      { kind: 'transition', transitionId: 't1' },
      { kind: 'transition', transitionId: 't3' },
    ]);
    expect(issues[1].message).toContain('blend');
  });

  it('checks each state once per version of it: an edit is seen, an untouched problem stays listed', () => {
    const p = twoStateProgram();
    const target = (q: typeof p) =>
      validateProgram(q, panda)
        .filter((i) => i.code === 'invalidValue')
        .map((i) => i.target);
    expect(target(p)).toEqual([]);
    // an edit as the store makes it: a new state object, the others kept
    const bad = structuredClone(p.states[2]);
    const elbow = bad.items[0];
    if (elbow.type !== 'property') throw new Error('fixture changed');
    elbow.goal = { type: 'Scalar', value: Number.NaN };
    const edited = { ...p, states: p.states.map((s, i) => (i === 2 ? bad : s)) };
    expect(target(edited)).toEqual([{ kind: 'item', stateId: 'rest', itemId: 'rest-elbow' }]);
    // another state edited: the bad one, untouched, is still reported, at its place
    const renamed = { ...edited, states: edited.states.map((s, i) => (i === 1 ? { ...s, name: 'Reach far' } : s)) };
    expect(target(renamed)).toEqual([{ kind: 'item', stateId: 'rest', itemId: 'rest-elbow' }]);
    expect(target(p)).toEqual([]);
    // the rest of the program is checked again when one of its fields is a new object
    const slow = { ...p, transitions: p.transitions.map((t, i) => (i === 0 ? { ...t, blend: -1 } : t)) };
    expect(target(slow)).toEqual([{ kind: 'transition', transitionId: 't1' }]);
    expect(target({ ...slow, name: 'renamed' })).toEqual([{ kind: 'transition', transitionId: 't1' }]);
    expect(target(p)).toEqual([]);
  });

  it("keeps each state's structural part per state object: ids are still checked across states, a problem is found at its state's place", () => {
    const p = twoStateProgram();
    const structural = (q: typeof p) =>
      validateProgram(q, panda)
        .filter((i) => i.code === 'invalidValue')
        .map((i) => [i.message, i.target]);
    expect(structural(p)).toEqual([]);
    // Rest's property given a goal of the wrong type, then a state inserted before it: its problem moves with it
    const wrongGoal = { ...p.states[2], items: [{ ...p.states[2].items[0], goal: { type: 'Translation', value: [0, 0, 0] } }] } as (typeof p.states)[number];
    const edited = { ...p, states: [p.states[0], p.states[1], wrongGoal, p.states[3]] };
    const problem = ['type: JointMatch takes a Scalar goal, not Translation', { kind: 'item', stateId: 'rest', itemId: 'rest-elbow' }];
    expect(structural(edited)).toEqual([problem]);
    const extra = { id: 'extra', name: 'Extra', kind: 'state' as const, position: { x: 0, y: 200 }, items: [] };
    expect(structural({ ...edited, states: [extra, ...edited.states] })).toEqual([problem]);
    // a new state reusing an id of an untouched one's property: the duplicate is the later one
    const copy = { ...extra, items: [p.states[2].items[0]] };
    expect(structural({ ...p, states: [...p.states.slice(0, 3), copy, p.states[3]] })).toEqual([
      ['id: duplicate property or group id "rest-elbow"', { kind: 'item', stateId: 'extra', itemId: 'rest-elbow' }],
    ]);
    expect(structural(p)).toEqual([]);
  });

  it('counts item ids across edits: a duplicate comes and goes with the state that brings it, within a state and with a state listed twice', () => {
    const p = twoStateProgram();
    const duplicates = (q: typeof p) => validateProgram(q, panda).filter((i) => i.message.includes('duplicate property'));
    const rest = p.states[2];
    const twin = { ...rest, id: 'twin', name: 'Twin' };
    expect(duplicates(p)).toEqual([]);
    expect(duplicates({ ...p, states: [...p.states, twin] }).map((i) => i.target)).toEqual([{ kind: 'item', stateId: 'twin', itemId: 'rest-elbow' }]);
    expect(duplicates({ ...p, states: [...p.states] })).toEqual([]); // the twin deleted again
    const doubled = { ...rest, items: [rest.items[0], rest.items[0]] };
    expect(duplicates({ ...p, states: [p.states[0], p.states[1], doubled, p.states[3]] })).toHaveLength(1);
    expect(duplicates(p)).toEqual([]);
    // the same state object twice (not one an edit makes, but a value the check is given)
    expect(duplicates({ ...p, states: [...p.states, rest] })).toHaveLength(1);
    expect(duplicates(p)).toEqual([]);
  });

  it('flags duplicate transitions, two transitions on one event, transitions out of Power Off and back to their own state', () => {
    const p = twoStateProgram();
    p.transitions.push({ ...p.transitions[1], id: 't2-again' });
    p.transitions.push({ id: 't5', from: 'reach', to: 'off', trigger: { type: 'event', label: 'person approaches' }, blend: 0 });
    p.transitions.push({ id: 't6', from: 'off', to: 'reach', trigger: { type: 'timer', seconds: 1 }, blend: 0 });
    p.transitions.push({ id: 't7', from: 'reach', to: 'reach', trigger: { type: 'event', label: 'again' }, blend: 0 });
    const issues = validateProgram(p, panda);
    expect(codes(issues)).toEqual(['leavesPowerOff', 'duplicateTransition', 'ambiguousEvent', 'selfTransition']);
    expect(issues.at(-1)).toMatchObject({
      message: 'Reach has a transition back to itself (event “again”): remove it or point it at another state',
      target: { kind: 'transition', transitionId: 't7' },
    });
    expect(sameTransition(p.transitions[1], p.transitions[4])).toBe(true);
    expect(sameTransition(p.transitions[0], p.transitions[2])).toBe(false);
  });

  it('warns of two states with one name, pointing at the later one', () => {
    const p = twoStateProgram();
    const reach = p.states.find((s) => s.id === 'reach')!;
    p.states.push({ ...reach, id: 'reach-2', position: { x: 500, y: 500 } });
    p.transitions.push({ id: 'to-twin', from: 'reach', to: 'reach-2', trigger: { type: 'event', label: 'twin' }, blend: 0 });
    p.transitions.push({ id: 'from-twin', from: 'reach-2', to: 'off', trigger: { type: 'event', label: 'done' }, blend: 0 });
    expect(validateProgram(p, panda).filter((i) => i.code === 'sameStateName')).toEqual([
      {
        severity: 'warning',
        code: 'sameStateName',
        message: 'two states are named Reach: Problems and the event log cannot tell them apart',
        target: { kind: 'state', stateId: 'reach-2' },
      },
    ]);
  });
});
