import { describe, expect, it } from 'vitest';
import { captureJointPose, captureLinkPose } from './capturePose';
import { isRefusal } from './stateEdits';
import { twoStateProgram } from './testPrograms';
import type { GroupItem, Program, PropertyItem } from './types';

const ok = (r: Program | { refused: string }): Program => {
  if (isRefusal(r)) throw new Error(r.refused);
  return r;
};
const items = (p: Program, id: string) => p.states.find((s) => s.id === id)!.items;
const pose = { translation: [0.5, 0.1, 0.3] as [number, number, number], rotation: [1, 0, 0, 0] as [number, number, number, number] };

describe('Use current pose', () => {
  it('adds a Joint Match per joint in one high-priority group, updating a joint the state already matches', () => {
    const p = ok(
      captureJointPose(twoStateProgram(), 'rest', [
        { name: 'panda_joint1', value: 0.25 },
        { name: 'panda_joint4', value: -1.5 },
      ]),
    );
    const [group, elbow] = items(p, 'rest') as [GroupItem, PropertyItem];
    expect(elbow).toMatchObject({ id: 'rest-elbow', goal: { type: 'Scalar', value: -1.5 } });
    expect(group).toMatchObject({ type: 'group', name: 'Captured joint pose', priority: 'high' });
    expect(group.items).toEqual([
      expect.objectContaining({
        name: 'Joint Match panda_joint1',
        behavior: { kind: 'JointMatch', joint: 'panda_joint1' },
        goal: { type: 'Scalar', value: 0.25 },
      }),
    ]);
  });

  it('sets the position and orientation of a link, finding existing matches inside groups too', () => {
    const p = ok(captureLinkPose(twoStateProgram(), 'reach', 'panda_hand', pose));
    const [hand, group] = items(p, 'reach') as [PropertyItem, GroupItem];
    expect(items(p, 'reach')).toHaveLength(2); // nothing added: both already existed
    expect(hand.goal).toEqual({ type: 'Translation', value: [0.5, 0.1, 0.3] });
    expect(group.items[0].goal).toEqual({ type: 'Rotation', value: [1, 0, 0, 0] });
    const fresh = ok(captureLinkPose(twoStateProgram(), 'rest', 'panda_link5', pose));
    expect((items(fresh, 'rest')[0] as GroupItem).items.map((i) => [i.behavior, i.goal])).toEqual([
      [
        { kind: 'PositionMatch', link: 'panda_link5' },
        { type: 'Translation', value: [0.5, 0.1, 0.3] },
      ],
      [
        { kind: 'OrientationMatch', link: 'panda_link5' },
        { type: 'Rotation', value: [1, 0, 0, 0] },
      ],
    ]);
  });

  it('refuses Power On/Off, a missing state and a pose not solved yet, saying why', () => {
    expect(captureJointPose(twoStateProgram(), 'on', [{ name: 'j', value: 0 }])).toEqual({ refused: expect.stringContaining('holds no properties') });
    expect(captureJointPose(twoStateProgram(), 'gone', [{ name: 'j', value: 0 }])).toEqual({ refused: 'That state no longer exists.' });
    expect(captureJointPose(twoStateProgram(), 'rest', [])).toEqual({ refused: 'There is no solved pose to capture yet.' });
    expect(captureLinkPose(twoStateProgram(), 'rest', 'panda_hand', null)).toEqual({ refused: 'There is no solved pose to capture yet.' });
  });
});
