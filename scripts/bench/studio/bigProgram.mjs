// A generated large program for the studio bench: `states` states of `perState` properties each, the
// properties copied (with fresh ids) from the Cobot example's, chained by timed transitions.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

export function bigProgram(root, states = 200, perState = 10) {
  const cobot = JSON.parse(readFileSync(join(root, 'public', 'examples', 'cobot.brio.json'), 'utf8'));
  const props = cobot.states.flatMap((s) => s.items.flatMap((i) => (i.type === 'group' ? i.items : [i])));
  const ids = cobot.states.map((s) => s.id);
  const on = cobot.states.find((s) => s.kind === 'powerOn');
  const off = cobot.states.find((s) => s.kind === 'powerOff');
  const middle = Array.from({ length: states - 2 }, (_, n) => ({
    id: `bench-state-${n}`,
    name: `State ${n + 1}`,
    kind: 'state',
    position: { x: 260 * (n % 20), y: 160 * Math.floor(n / 20) + 200 },
    items: Array.from({ length: perState }, (_, k) => ({ ...props[(n + k) % props.length], id: `bench-${n}-${k}`, name: `Property ${k + 1}` })),
  }));
  const chain = [on, ...middle, off];
  const transitions = chain.slice(1).map((s, n) => ({ id: `bench-t-${n}`, from: chain[n].id, to: s.id, trigger: { type: 'timer', seconds: 0.5 }, blend: 0.3 }));
  if (!ids.includes(on.id) || !ids.includes(off.id)) throw new Error('the Cobot example has no Power On/Off');
  return { ...cobot, name: `Bench: ${states} states × ${perState} properties`, states: chain, transitions };
}
