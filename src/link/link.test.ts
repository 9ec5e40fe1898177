// The link's pure parts: decoding (ROS 2 CDR and ROS 1 written by the real Foxglove writers, JSON),
// the command message, saved settings, jitter figures and the joint-name check.
import { parse } from '@foxglove/rosmsg';
import { MessageWriter as Ros1Writer } from '@foxglove/rosmsg-serialization';
import { MessageWriter as Ros2Writer } from '@foxglove/rosmsg2-serialization';
import { describe, expect, it } from 'vitest';
import { jointMismatch } from './commander';
import { decoderFor, readEventLabel, readJointState } from './decode';
import { intervalJitter, quantile } from './jitter';
import { commandVelocities, encodeJointCommand } from './jointCommand';
import { DEFAULT_LINK_SETTINGS, LINK_SETTINGS_KEY, loadLinkSettings, topicProblem } from './linkSettings';

const ROS2_JOINT_STATE = `std_msgs/Header header
string[] name
float64[] position
float64[] velocity
float64[] effort
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
`;
const ROS1_JOINT_STATE = `Header header
string[] name
float64[] position
float64[] velocity
float64[] effort
================================================================================
MSG: std_msgs/Header
uint32 seq
time stamp
string frame_id
`;

describe('decoding', () => {
  it('reads a ROS 2 CDR JointState, as foxglove_bridge sends it', () => {
    const msg = { header: { stamp: { sec: 12, nanosec: 500_000_000 }, frame_id: '' }, name: ['a', 'b'], position: [0.5, -1], velocity: [0.1, 0.2], effort: [] };
    const bytes = new Ros2Writer(parse(ROS2_JOINT_STATE, { ros2: true })).writeMessage(msg);
    const decode = decoderFor({
      topic: '/joint_states',
      encoding: 'cdr',
      schemaName: 'sensor_msgs/msg/JointState',
      schema: ROS2_JOINT_STATE,
      schemaEncoding: 'ros2msg',
    });
    expect(readJointState(decode(bytes), 0)).toEqual({ names: ['a', 'b'], positions: [0.5, -1], velocities: [0.1, 0.2], stamp: 12.5 });
  });

  it('reads ROS 1 and JSON JointStates and String events', () => {
    const ros1 = { header: { seq: 1, stamp: { sec: 3, nsec: 0 }, frame_id: '' }, name: ['j'], position: [2], velocity: [], effort: [] };
    const bytes = new Ros1Writer(parse(ROS1_JOINT_STATE)).writeMessage(ros1);
    const decode1 = decoderFor({
      topic: '/joint_states',
      encoding: 'ros1',
      schemaName: 'sensor_msgs/JointState',
      schema: ROS1_JOINT_STATE,
      schemaEncoding: 'ros1msg',
    });
    expect(readJointState(decode1(bytes), 0)).toEqual({ names: ['j'], positions: [2], velocities: [], stamp: 3 });
    const json = decoderFor({ topic: '/brio/events', encoding: 'json', schemaName: 'std_msgs/String', schema: '' });
    expect(readEventLabel(json(new TextEncoder().encode('{"data":"wave"}')))).toBe('wave');
    expect(readEventLabel('bare')).toBe('bare');
    expect(readEventLabel({ text: 'x' })).toBeNull();
  });

  it('names what it cannot read', () => {
    expect(() => decoderFor({ topic: '/cam', encoding: 'protobuf', schemaName: 'foxglove.Image', schema: '', schemaEncoding: 'protobuf' })).toThrow(
      '/cam: messages in protobuf (schema protobuf) cannot be read; the link reads ROS 2 CDR, ROS 1 and JSON',
    );
    expect(readJointState({ name: ['a', 'b'], position: [1] }, 0)).toBe('"position" must hold one number per name (2)');
    expect(readJointState({ name: 'a', position: [1] }, 0)).toBe('"name" is not a list of strings');
    // No stamp: the time it arrived; velocities of the wrong length are dropped.
    expect(readJointState({ name: ['a'], position: [1], velocity: [1, 2] }, 7)).toEqual({ names: ['a'], positions: [1], velocities: [], stamp: 7 });
  });
});

describe('the command', () => {
  it('is a JSON JointState with a ROS 2 or ROS 1 stamp and velocities over the solver step', () => {
    const sample = { names: ['a'], positions: [1], velocities: [0.5], stamp: 10.25 };
    expect(JSON.parse(new TextDecoder().decode(encodeJointCommand(sample, 'sensor_msgs/msg/JointState')))).toEqual({
      header: { stamp: { sec: 10, nanosec: 250_000_000 }, frame_id: '' },
      name: ['a'],
      position: [1],
      velocity: [0.5],
      effort: [],
    });
    expect(JSON.parse(new TextDecoder().decode(encodeJointCommand(sample, 'sensor_msgs/JointState'))).header.stamp).toEqual({ secs: 10, nsecs: 250_000_000 });
    expect(commandVelocities([1, 2], null, 0)).toEqual([0, 0]);
    expect(commandVelocities([1, 2], [0.5, 2.5], 0.5)).toEqual([1, -1]);
  });

  it('arms only for joints the robot has, naming the missing ones', () => {
    expect(jointMismatch(['a', 'b'], ['b', 'a', 'c'])).toBeNull();
    expect(jointMismatch(['a', 'x', 'y'], ['a', 'b'])).toBe('the robot has no joints named "x", "y" (of the program\'s 3); it reports 2: "a", "b"');
  });
});

describe('settings and figures', () => {
  it('loads saved settings field by field, defaults for anything unreadable', () => {
    const storage = (value: string | null) => ({ getItem: (k: string) => (k === LINK_SETTINGS_KEY ? value : null) });
    expect(loadLinkSettings(storage(null))).toEqual(DEFAULT_LINK_SETTINGS);
    expect(loadLinkSettings(storage('not json'))).toEqual(DEFAULT_LINK_SETTINGS);
    const saved = loadLinkSettings(storage(JSON.stringify({ url: 'ws://robot:9090', topics: { command: '/arm/cmd', feedback: 7 }, rateHz: 13 })));
    expect(saved).toEqual({ url: 'ws://robot:9090', topics: { ...DEFAULT_LINK_SETTINGS.topics, command: '/arm/cmd' }, rateHz: null });
    expect(loadLinkSettings(storage(JSON.stringify({ rateHz: 30 }))).rateHz).toBe(30);
    expect(topicProblem('joint_command')).toBe('"joint_command" must start with "/"');
    expect(topicProblem('/a b')).toBe('"/a b" must have no spaces');
  });

  it('reports publish jitter as percentiles of |interval − period|', () => {
    expect(quantile([1, 2, 3, 4], 0.5)).toBe(2);
    expect(intervalJitter([0, 10], 10)).toBeNull();
    const j = intervalJitter([0, 10, 20, 33, 40], 10)!;
    expect(j).toMatchObject({ count: 5, rate: 100, p50Ms: 0, maxMs: 3 });
    expect(j.p99Ms).toBe(3);
  });
});
