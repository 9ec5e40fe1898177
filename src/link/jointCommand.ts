// The command message: a sensor_msgs/JointState in JSON, as foxglove_bridge takes client
// publishing (it converts JSON to the ROS type named by the advertised schema).
import type { JointSample } from './types';

export const ROS2_JOINT_STATE = 'sensor_msgs/msg/JointState';
export const ROS1_JOINT_STATE = 'sensor_msgs/JointState';

const encoder = new TextEncoder();

/** The command schema name for a server: ROS 1 style if its joint states are named that way. */
export const commandSchemaName = (feedbackSchemaName: string | undefined) => (feedbackSchemaName === ROS1_JOINT_STATE ? ROS1_JOINT_STATE : ROS2_JOINT_STATE);

/** The JSON bytes of one command (an empty effort list: position control). */
export function encodeJointCommand(sample: JointSample, schemaName: string): Uint8Array {
  const sec = Math.floor(sample.stamp);
  const nano = Math.min(999_999_999, Math.round((sample.stamp - sec) * 1e9));
  const stamp = schemaName === ROS1_JOINT_STATE ? { secs: sec, nsecs: nano } : { sec, nanosec: nano };
  const msg = {
    header: { stamp, frame_id: '' },
    name: sample.names,
    position: sample.positions,
    velocity: sample.velocities,
    effort: [],
  };
  return encoder.encode(JSON.stringify(msg));
}

/**
 * Velocities of a command: the change since the previous command over the solver time between them
 * (the solver bounds each step by the URDF's velocity limits, so these stay within them); zero for the first.
 */
export function commandVelocities(positions: ArrayLike<number>, previous: ArrayLike<number> | null, dt: number): number[] {
  const out = new Array<number>(positions.length);
  for (let i = 0; i < positions.length; i++) out[i] = previous && dt > 0 ? (positions[i] - previous[i]) / dt : 0;
  return out;
}
