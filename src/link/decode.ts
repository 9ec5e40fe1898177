// Messages from the robot: a decoder per advertised channel (ROS 2 CDR, ROS 1, JSON), then the
// two shapes the link reads, sensor_msgs/JointState and std_msgs/String, checked field by field.
import { parse as parseMessageDefinition } from '@foxglove/rosmsg';
import { MessageReader as Ros1Reader } from '@foxglove/rosmsg-serialization';
import { MessageReader as Ros2Reader } from '@foxglove/rosmsg2-serialization';
import type { JointSample } from './types';

export type ChannelSchema = { topic: string; encoding: string; schemaName: string; schema: string; schemaEncoding?: string };
export type Decoder = (data: ArrayBufferView) => unknown;

const utf8 = new TextDecoder();

/** A decoder for the channel's messages; throws, naming the topic, for an encoding it cannot read. */
export function decoderFor(channel: ChannelSchema): Decoder {
  const { encoding, schemaEncoding, topic } = channel;
  if (encoding === 'json') return (data) => JSON.parse(utf8.decode(data)) as unknown;
  if (encoding === 'cdr' && schemaEncoding === 'ros2msg') {
    const reader = new Ros2Reader(parseMessageDefinition(channel.schema, { ros2: true }));
    return (data) => reader.readMessage(data);
  }
  if (encoding === 'ros1' && (schemaEncoding === 'ros1msg' || schemaEncoding === undefined)) {
    const reader = new Ros1Reader(parseMessageDefinition(channel.schema));
    return (data) => reader.readMessage(data);
  }
  throw new Error(
    `${topic}: messages in ${encoding}${schemaEncoding ? ` (schema ${schemaEncoding})` : ''} cannot be read; the link reads ROS 2 CDR, ROS 1 and JSON`,
  );
}

const isRecord = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null;
const numbers = (v: unknown): number[] | null => {
  if (!(Array.isArray(v) || v instanceof Float64Array)) return null;
  const out = Array.from(v as ArrayLike<unknown>);
  return out.every((x) => typeof x === 'number') ? (out as number[]) : null;
};

/** header.stamp in seconds: ROS 2 {sec, nanosec}, ROS 1 {sec, nsec} or {secs, nsecs}; null if absent. */
function stampSeconds(msg: Record<string, unknown>): number | null {
  const stamp = isRecord(msg.header) ? msg.header.stamp : undefined;
  if (!isRecord(stamp)) return null;
  const sec = stamp.sec ?? stamp.secs;
  const nano = stamp.nanosec ?? stamp.nsec ?? stamp.nsecs;
  return typeof sec === 'number' && typeof nano === 'number' ? sec + nano * 1e-9 : null;
}

/** A sensor_msgs/JointState as a sample, or why it is not one. */
export function readJointState(msg: unknown, receivedAt: number): JointSample | string {
  if (!isRecord(msg)) return 'not a message object';
  const names = msg.name;
  if (!Array.isArray(names) || !names.every((n) => typeof n === 'string')) return '"name" is not a list of strings';
  const positions = numbers(msg.position);
  if (!positions || positions.length !== names.length) return `"position" must hold one number per name (${names.length})`;
  const velocities = numbers(msg.velocity) ?? [];
  return { names: names as string[], positions, velocities: velocities.length === names.length ? velocities : [], stamp: stampSeconds(msg) ?? receivedAt };
}

/** A std_msgs/String's text (`data`), a bare JSON string, or null. */
export function readEventLabel(msg: unknown): string | null {
  if (typeof msg === 'string') return msg;
  return isRecord(msg) && typeof msg.data === 'string' ? msg.data : null;
}
