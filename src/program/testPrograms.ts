// Small hand-built programs shared by the program tests (not shipped in the app bundle's paths).
import { PROGRAM_FORMAT, PROGRAM_VERSION, type Program } from './types';

/** Power On → Reach (position match on panda_hand) ⇄ Rest (joint match), Reach → Power Off. */
export function twoStateProgram(): Program {
  return {
    format: PROGRAM_FORMAT,
    version: PROGRAM_VERSION,
    name: 'Two states',
    robot: { preset: 'panda' },
    rootBounds: [0, 1, 2, 3, 4, 5].map(() => ({ value: 0, delta: 0 })) as Program['rootBounds'],
    environment: [],
    states: [
      { id: 'on', name: 'Power On', kind: 'powerOn', position: { x: 0, y: 0 }, items: [] },
      {
        id: 'reach',
        name: 'Reach',
        kind: 'state',
        position: { x: 200, y: 0 },
        items: [
          {
            type: 'property',
            id: 'reach-hand',
            name: 'Hand',
            behavior: { kind: 'PositionMatch', link: 'panda_hand' },
            goal: { type: 'Translation', value: [0.4, 0, 0.5] },
          },
          {
            type: 'group',
            id: 'reach-group',
            name: 'Keep level',
            priority: 'high',
            items: [
              {
                type: 'property',
                id: 'reach-level',
                name: 'Level',
                behavior: { kind: 'OrientationMatch', link: 'panda_hand' },
                goal: { type: 'Rotation', value: [0, 0, 0, 2] },
              },
            ],
          },
        ],
      },
      {
        id: 'rest',
        name: 'Rest',
        kind: 'state',
        position: { x: 400, y: 0 },
        items: [
          {
            type: 'property',
            id: 'rest-elbow',
            name: 'Elbow',
            behavior: { kind: 'JointMatch', joint: 'panda_joint4' },
            goal: { type: 'Scalar', value: -2 },
            muted: false,
          },
        ],
      },
      { id: 'off', name: 'Power Off', kind: 'powerOff', position: { x: 600, y: 0 }, items: [] },
    ],
    transitions: [
      { id: 't1', from: 'on', to: 'reach', trigger: { type: 'timer', seconds: 1 }, blend: 0.5 },
      { id: 't2', from: 'reach', to: 'rest', trigger: { type: 'event', label: 'person approaches' }, blend: 1 },
      { id: 't3', from: 'rest', to: 'reach', trigger: { type: 'timer', seconds: 2 }, blend: 1 },
      { id: 't4', from: 'reach', to: 'off', trigger: { type: 'event', label: 'stop' }, blend: 0 },
    ],
    settings: { seed: 3 },
  };
}
