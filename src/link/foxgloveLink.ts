// The robot link over the Foxglove WebSocket protocol (what foxglove_bridge serves on ROS 1 and
// ROS 2 robots), through the official client. It subscribes to the feedback and event topics as
// the server advertises them, publishes commands as JSON on a client channel, probes the round
// trip with a parameter request where the server has parameters, and retries every second after
// the server goes away until `disconnect`.
import { FoxgloveClient, type Channel, type ServerInfo } from './wsProtocol';
import { decoderFor, readEventLabel, readJointState, type Decoder } from './decode';
import { commandSchemaName, encodeJointCommand } from './jointCommand';
import type { JointSample, LinkSocket, LinkStatus, LinkTopics, RobotLink, SocketFactory, TopicInfo, Unsubscribe } from './types';

/** Both names of the protocol: the Foxglove SDK's server speaks the first, foxglove_bridge the second. */
export const SUBPROTOCOLS = ['foxglove.sdk.v1', FoxgloveClient.SUPPORTED_SUBPROTOCOL];
const RETRY_MS = 1000;
const PROBE_MS = 1000;
/** Above this many unsent bytes the server is not keeping up: a command is dropped, not queued behind stale ones. */
const MAX_BUFFERED = 256 * 1024;
const PROBE_PARAMETER = 'brio_link_round_trip_probe';

type Subscription = { topic: string; decode: Decoder; kind: 'feedback' | 'events' };
type Connection = { socket: LinkSocket; client: FoxgloveClient; info: ServerInfo | null };

export type FoxgloveLinkOptions = { now?: () => number; retryMs?: number };

export class FoxgloveLink implements RobotLink {
  private current: LinkStatus = { phase: 'idle' };
  private url = '';
  private topics: LinkTopics | null = null;
  private conn: Connection | null = null;
  private channels = new Map<number, Channel>();
  private subscriptions = new Map<number, Subscription>();
  private commandChannel: { id: number; schemaName: string } | null = null;
  private attempt = 0;
  private everConnected = false;
  private retry: ReturnType<typeof setTimeout> | null = null;
  private probeTimer: ReturnType<typeof setInterval> | null = null;
  private probe: { id: string; sentAt: number } | null = null;
  private readonly listeners = {
    status: new Set<(s: LinkStatus) => void>(),
    joints: new Set<(s: JointSample) => void>(),
    events: new Set<(l: string) => void>(),
  };
  private readonly now: () => number;
  private readonly retryMs: number;

  constructor(
    private readonly makeSocket: SocketFactory,
    options: FoxgloveLinkOptions = {},
  ) {
    this.now = options.now ?? (() => performance.now());
    this.retryMs = options.retryMs ?? RETRY_MS;
  }

  connect(url: string, topics: LinkTopics) {
    this.disconnect();
    this.url = url;
    this.topics = topics;
    this.everConnected = false;
    const problem = urlProblem(url);
    if (problem) return this.setStatus({ phase: 'failed', url, message: problem });
    this.open();
  }

  disconnect() {
    this.topics = null;
    this.clearTimers();
    this.closeConnection();
    if (this.current.phase !== 'idle') this.setStatus({ phase: 'idle' });
  }

  status(): LinkStatus {
    return this.current;
  }

  onStatus(listener: (s: LinkStatus) => void): Unsubscribe {
    return subscribe(this.listeners.status, listener);
  }

  onJoints(listener: (s: JointSample) => void): Unsubscribe {
    return subscribe(this.listeners.joints, listener);
  }

  onEvent(listener: (label: string) => void): Unsubscribe {
    return subscribe(this.listeners.events, listener);
  }

  publishJoints(sample: JointSample): boolean {
    const conn = this.conn;
    if (this.current.phase !== 'connected' || !this.current.canPublish || !conn || !this.topics) return false;
    if (conn.socket.readyState > 1) {
      this.onClose(conn); // closing before its close event: report it now, not after more frames
      return false;
    }
    if (conn.socket.readyState !== 1 || conn.socket.bufferedAmount > MAX_BUFFERED) return false;
    if (!this.commandChannel) {
      const feedback = [...this.channels.values()].find((c) => c.topic === this.topics!.feedback);
      const schemaName = commandSchemaName(feedback?.schemaName);
      this.commandChannel = { id: conn.client.advertise({ topic: this.topics.command, encoding: 'json', schemaName }), schemaName };
    }
    conn.client.sendMessage(this.commandChannel.id, encodeJointCommand(sample, this.commandChannel.schemaName));
    return true;
  }

  private open() {
    this.attempt += 1;
    if (this.current.phase !== 'lost') this.setStatus({ phase: 'connecting', url: this.url, attempt: this.attempt });
    let socket: LinkSocket;
    try {
      socket = this.makeSocket(this.url, SUBPROTOCOLS);
    } catch (e) {
      return this.setStatus({ phase: 'failed', url: this.url, message: `cannot open ${this.url}: ${e instanceof Error ? e.message : String(e)}` });
    }
    const client = new FoxgloveClient({ ws: socket });
    const conn: Connection = { socket, client, info: null };
    this.conn = conn;
    const mine =
      <A extends unknown[]>(fn: (...args: A) => void) =>
      (...args: A) => {
        if (this.conn === conn) fn(...args);
      };
    client.on(
      'serverInfo',
      mine((info: ServerInfo) => this.onServerInfo(conn, info)),
    );
    client.on(
      'advertise',
      mine((chs: Channel[]) => this.onAdvertise(chs)),
    );
    client.on(
      'unadvertise',
      mine((ids: number[]) => this.onUnadvertise(ids)),
    );
    client.on(
      'message',
      mine((m) => this.onMessage(m.subscriptionId, m.data)),
    );
    client.on(
      'parameterValues',
      mine((p) => this.onParameterValues(p.id)),
    );
    client.on(
      'status',
      mine((s) => s.level >= 1 && this.patchConnected({ serverMessage: s.message })),
    );
    client.on('error', () => {}); // a close follows; its handler reports
    client.on(
      'close',
      mine(() => this.onClose(conn)),
    );
  }

  private onServerInfo(conn: Connection, info: ServerInfo) {
    conn.info = info;
    const json = !info.supportedEncodings || info.supportedEncodings.includes('json');
    this.setStatus({
      phase: 'connected',
      url: this.url,
      serverName: info.name,
      topics: [...this.channels.values()].map(topicInfo),
      canPublish: info.capabilities.includes('clientPublish') && json,
      latencyMs: null,
      capabilities: info.capabilities,
      reconnected: this.everConnected,
      serverMessage: null,
    });
    this.everConnected = true;
    this.attempt = 0;
    if (info.capabilities.includes('parameters')) this.startProbe(conn);
  }

  private onAdvertise(channels: Channel[]) {
    for (const c of channels) this.channels.set(c.id, c);
    const topics = this.topics!;
    const subscribed = new Set([...this.subscriptions.values()].map((s) => s.topic));
    for (const c of channels) {
      const kind = c.topic === topics.feedback ? 'feedback' : c.topic === topics.events ? 'events' : null;
      if (!kind || subscribed.has(c.topic)) continue;
      let decode: Decoder;
      try {
        decode = decoderFor(c);
      } catch (e) {
        this.patchConnected({ serverMessage: (e as Error).message });
        continue;
      }
      this.subscriptions.set(this.conn!.client.subscribe(c.id), { topic: c.topic, decode, kind });
    }
    this.patchConnected({ topics: [...this.channels.values()].map(topicInfo) });
  }

  private onUnadvertise(ids: number[]) {
    for (const id of ids) {
      const topic = this.channels.get(id)?.topic;
      this.channels.delete(id);
      for (const [sub, s] of this.subscriptions) if (s.topic === topic) this.subscriptions.delete(sub);
    }
    this.patchConnected({ topics: [...this.channels.values()].map(topicInfo) });
  }

  private onMessage(subscriptionId: number, data: ArrayBufferView) {
    const sub = this.subscriptions.get(subscriptionId);
    if (!sub) return;
    let msg: unknown;
    try {
      msg = sub.decode(data);
    } catch (e) {
      return this.patchConnected({ serverMessage: `${sub.topic}: a message could not be decoded: ${(e as Error).message}` });
    }
    if (sub.kind === 'events') {
      const label = readEventLabel(msg);
      if (label !== null) for (const l of this.listeners.events) l(label);
      return;
    }
    const sample = readJointState(msg, Date.now() / 1000);
    if (typeof sample === 'string') return this.patchConnected({ serverMessage: `${sub.topic}: ${sample}` });
    for (const l of this.listeners.joints) l(sample);
  }

  private onParameterValues(id: string | undefined) {
    if (!this.probe || id !== this.probe.id) return;
    this.patchConnected({ latencyMs: this.now() - this.probe.sentAt });
    this.probe = null;
  }

  private startProbe(conn: Connection) {
    let n = 0;
    const send = () => {
      if (this.probe && this.now() - this.probe.sentAt < 5000) return; // one in flight
      this.probe = { id: `brio-probe-${++n}`, sentAt: this.now() };
      conn.client.getParameters([PROBE_PARAMETER], this.probe.id);
    };
    send();
    this.probeTimer = setInterval(send, PROBE_MS);
  }

  private onClose(conn: Connection) {
    const wasConnected = conn.info !== null;
    this.closeConnection();
    if (!this.topics) return;
    const message = wasConnected
      ? `the server at ${this.url} went away`
      : this.current.phase === 'lost'
        ? this.current.message
        : `no server answered at ${this.url}`;
    this.setStatus({ phase: 'lost', url: this.url, message, attempt: this.attempt + 1, everConnected: this.everConnected });
    this.retry = setTimeout(() => {
      this.retry = null;
      if (this.topics) this.open();
    }, this.retryMs);
  }

  private closeConnection() {
    if (this.probeTimer) clearInterval(this.probeTimer);
    this.probeTimer = null;
    this.probe = null;
    const conn = this.conn;
    this.conn = null;
    this.channels.clear();
    this.subscriptions.clear();
    this.commandChannel = null;
    if (conn && conn.socket.readyState <= 1) conn.client.close();
  }

  private clearTimers() {
    if (this.retry) clearTimeout(this.retry);
    this.retry = null;
    this.attempt = 0;
  }

  private patchConnected(patch: Partial<Extract<LinkStatus, { phase: 'connected' }>>) {
    if (this.current.phase !== 'connected') return;
    this.setStatus({ ...this.current, ...patch });
  }

  private setStatus(status: LinkStatus) {
    this.current = status;
    for (const l of this.listeners.status) l(status);
  }
}

function subscribe<T>(set: Set<T>, listener: T): Unsubscribe {
  set.add(listener);
  return () => set.delete(listener);
}

const topicInfo = (c: Channel): TopicInfo => ({ topic: c.topic, schemaName: c.schemaName, encoding: c.encoding });

/** Why a URL cannot be a link's address, or null. */
export function urlProblem(url: string): string | null {
  let parsed: URL;
  try {
    parsed = new URL(url);
  } catch {
    return `"${url.slice(0, 80)}" is not a URL (expected ws://host:port)`;
  }
  if (parsed.protocol !== 'ws:' && parsed.protocol !== 'wss:') return `"${url.slice(0, 80)}" must start with ws:// or wss://`;
  return null;
}
