// `npm run play` on programs whose robot is embedded URDF text ({ urdf, name }): a custom 2-link
// arm and a copy of the Panda, through the same `playFile` as the CLI (jsdom's DOMParser in Node).
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { playFile } from '../scripts/play/main';
import { twoStateProgram } from '../src/program/testPrograms';
import type { Program } from '../src/program/types';
import { readRobotFile } from './helpers/wasm';

const TWO_LINK = `<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="arm"/>
  <link name="tip"><collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="2"/></joint>
  <joint name="elbow" type="revolute"><parent link="arm"/><child link="tip"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="2"/></joint>
</robot>`;

function write(program: Program): string {
  const file = join(mkdtempSync(join(tmpdir(), 'brio-play-')), 'program.brio.json');
  writeFileSync(file, JSON.stringify(program));
  return file;
}

const play = (program: string, duration: number) => playFile({ program, events: null, duration, out: null, rate: 60 });

describe('npm run play with an embedded URDF', () => {
  it('plays a custom 2-link arm: the joint match is reached', async () => {
    const p = twoStateProgram();
    p.robot = { urdf: TWO_LINK, name: 'Two link' };
    p.states[1].items = [
      { type: 'property', id: 'bend', name: 'Bend', behavior: { kind: 'JointMatch', joint: 'elbow' }, goal: { type: 'Scalar', value: 0.8 } },
    ];
    p.states[2].items = [
      { type: 'property', id: 'lift', name: 'Lift', behavior: { kind: 'JointMatch', joint: 'shoulder' }, goal: { type: 'Scalar', value: 0.5 } },
    ];
    const t = await play(write(p), 3);
    expect(t.robot).toBe('Two link');
    expect(t.jointNames).toEqual(['shoulder', 'elbow']);
    const last = t.frames.at(-1)!;
    expect(last.state).toBe('Reach');
    expect(last.joints[1]).toBeCloseTo(0.8, 1);
    expect(t.frames.length).toBe(181);
  });

  it('plays an embedded copy of the Panda exactly like the Panda preset', async () => {
    const preset = twoStateProgram();
    const embedded = twoStateProgram();
    embedded.robot = { urdf: readRobotFile('panda/urdf/panda.urdf'), name: 'My Panda' };
    const [a, b] = [await play(write(preset), 1.5), await play(write(embedded), 1.5)];
    expect(b.robot).toBe('My Panda');
    expect(b.jointNames).toEqual(a.jointNames);
    expect(b.frames.map((f) => f.state)).toEqual(a.frames.map((f) => f.state));
    expect(b.frames.at(-1)!.state).toBe('Reach');
    expect(b.frames.flatMap((f) => f.joints).every(Number.isFinite)).toBe(true);
  });
});
