// The headless runner (`npm run play`) on both shipped examples, against stored expected
// trajectories (same seed). Regenerate after an intended change with:
//   npm run play -- public/examples/kiosk.brio.json --events tests/fixtures/kiosk.events.json --duration 3.5 --out tests/fixtures/kiosk.expected.json
//   npm run play -- public/examples/cobot.brio.json --events tests/fixtures/cobot.events.json --duration 4 --out tests/fixtures/cobot.expected.json
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { playFile } from '../scripts/play/main';
import type { Trajectory } from '../src/playback/trajectory';

/** Joint values and base poses may differ in the last bits between JS engines (Math.sin/acos in slerp); nothing else may. */
const TOLERANCE = 1e-9;

function compare(actual: Trajectory, expected: Trajectory) {
  expect(actual.jointNames).toEqual(expected.jointNames);
  expect(actual.log).toEqual(expected.log);
  expect(actual.frames.length).toBe(expected.frames.length);
  let worst = 0;
  actual.frames.forEach((f, i) => {
    const e = expected.frames[i];
    expect({ t: f.t, state: f.state, events: f.events }).toEqual({ t: e.t, state: e.state, events: e.events });
    const a = [...f.joints, ...f.base.translation, ...f.base.rotation];
    const b = [...e.joints, ...e.base.translation, ...e.base.rotation];
    a.forEach((v, k) => (worst = Math.max(worst, Math.abs(v - b[k]))));
  });
  expect(worst).toBeLessThanOrEqual(TOLERANCE);
}

const expected = (name: string): Trajectory => JSON.parse(readFileSync(new URL(`fixtures/${name}.expected.json`, import.meta.url), 'utf8'));

describe('headless playback of the shipped examples', () => {
  it('Kiosk on Pepper: idles, greets the approaching person, refuses "shut down" while greeting', async () => {
    const run = () => playFile({ program: 'public/examples/kiosk.brio.json', events: 'tests/fixtures/kiosk.events.json', duration: 3.5, out: null, rate: 60 });
    const t = await run();
    compare(t, expected('kiosk'));
    const states = [...new Set(t.frames.map((f) => f.state))];
    expect(states).toEqual(['Power On', 'Idle', 'Greeting']);
    const head = t.jointNames.indexOf('HeadYaw');
    const at = (s: number) => t.frames.find((f) => f.t >= s)!.joints[head];
    expect(Math.abs(at(3.4) - at(1.4))).toBeGreaterThan(0.1); // the head turns toward the person
    expect(t.log.find((e) => e.kind === 'rejected')).toMatchObject({ event: 'shut down', stateId: 'greeting' });
  }, 60_000);

  it('Cobot on the Panda: timed keyframes, "stop" refused until Pick, identical on a second run', async () => {
    const run = () => playFile({ program: 'public/examples/cobot.brio.json', events: 'tests/fixtures/cobot.events.json', duration: 4, out: null, rate: 60 });
    const t = await run();
    compare(t, expected('cobot'));
    expect(await run()).toEqual(t); // bit-identical run to run
    expect(t.frames.map((f) => f.state).filter((s, i, a) => s !== a[i - 1])).toEqual(['Power On', 'Above pick', 'Pick', 'Power Off']);
  }, 60_000);
});
