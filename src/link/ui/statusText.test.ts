import { describe, expect, it } from 'vitest';
import { describeLinkStatus } from './statusText';

describe('the link status in words', () => {
  it('says "lost" only of a connection there was; before the first one, "not connected", retrying either way', () => {
    const lost = { phase: 'lost', url: 'ws://127.0.0.1:8765', attempt: 3 } as const;
    expect(describeLinkStatus({ ...lost, message: 'no server answered at ws://127.0.0.1:8765', everConnected: false })).toBe(
      'Not connected: no server answered at ws://127.0.0.1:8765; retrying (attempt 3)…',
    );
    expect(describeLinkStatus({ ...lost, message: 'the server at ws://127.0.0.1:8765 went away', everConnected: true })).toBe(
      'Connection lost: the server at ws://127.0.0.1:8765 went away; retrying (attempt 3)…',
    );
  });
});
