// The link's status in words, for the panel's status line (one place, so the words stay the same).
import type { LinkStatus } from '../types';

export function describeLinkStatus(s: LinkStatus): string {
  switch (s.phase) {
    case 'idle':
      return 'Not connected';
    case 'connecting':
      return `Connecting to ${s.url}…`;
    case 'failed':
      return s.message;
    case 'lost':
      return `${s.everConnected ? 'Connection lost' : 'Not connected'}: ${s.message}; retrying (attempt ${s.attempt})…`;
    case 'connected': {
      const latency = s.latencyMs === null ? 'latency unknown (the server answers no probe)' : `round trip ${s.latencyMs.toFixed(1)} ms`;
      return `${s.reconnected ? 'Connected again' : 'Connected'} to ${s.serverName} · ${s.topics.length} topics · ${latency}`;
    }
  }
}

/** The publishing part: armed and how fast, or why not. */
export function describePublishing(armed: boolean, perSecond: number, canPublish: boolean): string {
  if (!canPublish) return 'this server does not accept commands';
  return armed ? `armed · publishing ${perSecond}/s` : 'not armed · nothing is published';
}
