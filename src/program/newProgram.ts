// The program a New command starts from: a Power On and a Power Off, nothing between.
import { newId } from './ids';
import { PROGRAM_FORMAT, PROGRAM_VERSION, type Program, type ProgramRobot } from './types';

export const FIXED_ROOT: Program['rootBounds'] = [0, 1, 2, 3, 4, 5].map(() => ({ value: 0, delta: 0 })) as Program['rootBounds'];

export function newProgram(robot: ProgramRobot = { preset: 'panda' }, name = 'Untitled program'): Program {
  const on = newId('state');
  const off = newId('state');
  return {
    format: PROGRAM_FORMAT,
    version: PROGRAM_VERSION,
    name,
    robot,
    rootBounds: FIXED_ROOT.map((b) => ({ ...b })) as Program['rootBounds'],
    environment: [],
    states: [
      { id: on, name: 'Power On', kind: 'powerOn', position: { x: 0, y: 120 }, items: [] },
      { id: off, name: 'Power Off', kind: 'powerOff', position: { x: 520, y: 120 }, items: [] },
    ],
    transitions: [],
    settings: { seed: 1 },
  };
}
