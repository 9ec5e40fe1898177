import { describe, expect, it } from 'vitest';
import { MIGRATED_BLEND } from './migrations';
import { parseProgramValue } from './parseProgram';

/** A version-0 ("legacy") file: bare preset id, flat x/y, `properties`, `event`/`after`. */
const legacy = {
  format: 'brio.program',
  version: 0,
  name: 'Old wave',
  robot: 'panda',
  states: [
    { id: 'on', name: 'Power On', kind: 'powerOn', x: 0, y: 10, properties: [] },
    {
      id: 'wave',
      name: 'Wave',
      kind: 'state',
      x: 200,
      y: 10,
      properties: [
        {
          type: 'property',
          id: 'w',
          name: 'Wave',
          behavior: { kind: 'JointLiveliness', joint: 'panda_joint1', frequency: 1 },
          goal: { type: 'Scalar', value: 0.3 },
        },
      ],
    },
    { id: 'off', name: 'Power Off', kind: 'powerOff', x: 400, y: 10, properties: [] },
  ],
  transitions: [
    { id: 'a', from: 'on', to: 'wave', after: 1 },
    { id: 'b', from: 'wave', to: 'off', event: 'bye' },
  ],
};

describe('migrations', () => {
  it('version 0 → 1: robot, layout, items, triggers, blends, root bounds, environment, settings', () => {
    const r = parseProgramValue(legacy);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.migratedFrom).toBe(0);
    const p = r.program;
    expect(p.version).toBe(1);
    expect(p.robot).toEqual({ preset: 'panda' });
    expect(p.rootBounds).toHaveLength(6);
    expect(p.environment).toEqual([]);
    expect(p.settings).toEqual({ seed: 0 });
    expect(p.states[1]).toEqual({ id: 'wave', name: 'Wave', kind: 'state', position: { x: 200, y: 10 }, items: legacy.states[1].properties });
    expect(p.transitions).toEqual([
      { id: 'a', from: 'on', to: 'wave', trigger: { type: 'timer', seconds: 1 }, blend: MIGRATED_BLEND },
      { id: 'b', from: 'wave', to: 'off', trigger: { type: 'event', label: 'bye' }, blend: MIGRATED_BLEND },
    ]);
  });

  it('reports a broken version-0 file in its own terms', () => {
    const broken = { ...legacy, transitions: [{ id: 'a', from: 'on', to: 'wave', after: 1, event: 'x' }], states: [{ ...legacy.states[0], x: 'left' }] };
    const r = parseProgramValue(broken);
    expect(!r.ok && r.issues).toEqual([
      { path: '$.states[0].x', message: '(version 0 file) Invalid input: expected number, received string' },
      { path: '$.transitions[0]', message: '(version 0 file) a version 0 transition has exactly one of "event" or "after"' },
    ]);
  });

  it('checks the migrated result against the current schema', () => {
    const r = parseProgramValue({ ...legacy, transitions: [{ id: 'a', from: 'on', to: 'wave', after: -1 }] });
    expect(!r.ok && r.issues).toEqual([{ path: '$.transitions[0].trigger.seconds', message: 'Too small: expected number to be >0' }]);
  });

  it('refuses a version that is not a whole number', () => {
    const r = parseProgramValue({ ...legacy, version: '1' });
    expect(!r.ok && r.issues[0].path).toBe('$.version');
  });
});
