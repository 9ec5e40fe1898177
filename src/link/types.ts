// The robot link behind one small interface: connect, status, publish joints, subscribe to the
// robot's joints and events. The studio and the headless runner only use this, so another
// transport (rosbridge v2, say) can sit beside the Foxglove one without touching either.
import type { IWebSocket } from './wsProtocol';

/** The three topics of a link (ROS names). */
export type LinkTopics = {
  /** Where joint commands go (sensor_msgs/JointState). */
  command: string;
  /** Where the robot's joint states come from (sensor_msgs/JointState). */
  feedback: string;
  /** Where the robot's events come from (std_msgs/String). */
  events: string;
};

export const DEFAULT_LINK_URL = 'ws://127.0.0.1:8765';
export const DEFAULT_TOPICS: LinkTopics = { command: '/joint_command', feedback: '/joint_states', events: '/brio/events' };

/** A set of joint values at one moment (radians or metres; `stamp` in seconds since the Unix epoch). */
export type JointSample = { names: string[]; positions: number[]; velocities: number[]; stamp: number };

export type TopicInfo = { topic: string; schemaName: string; encoding: string };

export type LinkStatus =
  | { phase: 'idle' }
  | { phase: 'connecting'; url: string; attempt: number }
  | {
      phase: 'connected';
      url: string;
      serverName: string;
      /** What the server advertises. */
      topics: TopicInfo[];
      /** Whether the server accepts client publishing in JSON (needed to command the robot). */
      canPublish: boolean;
      /** Round trip of the last probe (ms), or null where the server cannot answer one. */
      latencyMs: number | null;
      /** What the server can do (clientPublish, parameters, time, …). */
      capabilities: string[];
      /** Set after the server went away and came back. */
      reconnected: boolean;
      /** The server's last warning or error status message. */
      serverMessage: string | null;
    }
  /** The server went away, or none answered yet (`everConnected` false); the link retries until `disconnect`. */
  | { phase: 'lost'; url: string; message: string; attempt: number; everConnected: boolean }
  /** A problem that retrying will not fix (bad URL). */
  | { phase: 'failed'; url: string; message: string };

export type Unsubscribe = () => void;

export interface RobotLink {
  connect(url: string, topics: LinkTopics): void;
  disconnect(): void;
  status(): LinkStatus;
  onStatus(listener: (status: LinkStatus) => void): Unsubscribe;
  /** Sends one command; false (and nothing sent) when the link cannot publish now. */
  publishJoints(sample: JointSample): boolean;
  onJoints(listener: (sample: JointSample) => void): Unsubscribe;
  onEvent(listener: (label: string) => void): Unsubscribe;
}

/** What the link needs of a WebSocket: the browser's and the `ws` package's both have it. */
export type LinkSocket = IWebSocket & { readonly readyState: number; readonly bufferedAmount: number };
export type SocketFactory = (url: string, protocols: string[]) => LinkSocket;
