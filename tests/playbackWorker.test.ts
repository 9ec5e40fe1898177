// The worker's message handler hosting the playback session: the real wasm solver, the real
// fixed-rate loop on real timers, driven by protocol messages as the app sends them.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { createHandler } from '../src/worker/handleMessage';
import type { FromSolver, LoopFrame, ToSolver } from '../src/worker/protocol';
import type { WasmApi } from '../src/solver/types';
import { greeterProgram, pandaKeyframes } from './fixtures/compiledPrograms';
import { loadWasm, readRobotFile } from './helpers/wasm';
import { allParts } from '../src/worker/programParts';

let api: WasmApi;
let handler: ReturnType<typeof createHandler> | null = null;
beforeAll(async () => {
  api = await loadWasm();
});
afterEach(() => handler?.dispose());

function start() {
  handler = createHandler(api);
  const replies: FromSolver[] = [];
  const frames: LoopFrame[] = [];
  const send = (msg: ToSolver) => handler!.handle(msg, (m) => (m.type === 'frame' ? frames.push(m.frame) : replies.push(m)));
  return { replies, frames, send };
}
const wait = (ms: number) => new Promise((r) => setTimeout(r, ms));
const urdf = () => readRobotFile('panda/urdf/panda.urdf');

describe('the worker solve loop', () => {
  it('solves at a fixed rate after loadProgram, without any solve requests', async () => {
    const { replies, frames, send } = start();
    send({ type: 'loadProgram', id: 1, urdf: urdf(), program: allParts(pandaKeyframes()) });
    expect(replies[0]).toMatchObject({ type: 'programLoaded', id: 1, status: { mode: 'preview', rate: 60 } });
    await wait(500);
    expect(frames.length).toBeGreaterThan(10); // ~30 at 60 Hz; the machine is shared, so no exact count
    expect(frames.length).toBeLessThanOrEqual(31);
    expect(frames.every((f) => f.status.mode === 'preview')).toBe(true);
    const times = frames.map((f) => f.solverTime);
    expect(times.every((t, i) => i === 0 || t > times[i - 1])).toBe(true);
  });

  it('plays, takes an event, reports a rejected one, and changes rate on command', async () => {
    const { replies, frames, send } = start();
    send({ type: 'loadProgram', id: 1, urdf: urdf(), program: allParts(greeterProgram()) });
    send({ type: 'control', id: 2, command: { type: 'play' } });
    await wait(700); // past Power On's 0.5 s timer
    send({ type: 'control', id: 3, command: { type: 'fire', label: 'person approaches' } });
    send({ type: 'control', id: 4, command: { type: 'fire', label: 'wave' } });
    const fired = replies.filter((r) => r.type === 'controlled' && r.fired).map((r) => (r as { fired: unknown }).fired);
    expect(fired[0]).toMatchObject({ ok: true, transition: { id: 'idle-greet' } });
    expect(fired[1]).toMatchObject({ ok: false, message: expect.stringContaining('no transition "wave" leaves Greet') });
    await wait(100);
    expect(frames.at(-1)!.status.playback!.activeStateId).toBe('greet');
    const log = [...frames.flatMap((f) => f.status.log), ...replies.flatMap((r) => (r.type === 'controlled' ? r.status.log : []))];
    expect(log.map((e) => e.kind).sort()).toEqual(['rejected', 'start', 'transition', 'transition']);
    send({ type: 'control', id: 5, command: { type: 'rate', hz: 30 } });
    expect(replies.at(-1)).toMatchObject({ type: 'controlled', id: 5, status: { rate: 30 } });
    await wait(200);
    expect(frames.at(-1)!.status.rate).toBe(30);
    send({ type: 'control', id: 6, command: { type: 'rate', hz: 0 } });
    expect(replies.at(-1)).toMatchObject({ type: 'failed', id: 6, error: { message: expect.stringContaining('between 1 and 1000') } });
  });

  it('stops solving the previous program when a new one is refused', async () => {
    const { replies, frames, send } = start();
    send({ type: 'loadProgram', id: 1, urdf: urdf(), program: allParts(pandaKeyframes()) });
    await wait(200);
    expect(frames.length).toBeGreaterThan(0);
    const bad = { ...pandaKeyframes(), objectives: [{ name: 'x', kind: 'PositionMatch' as const, link: 'no_such_link' }] };
    send({ type: 'loadProgram', id: 2, urdf: urdf(), program: allParts(bad) });
    expect(replies[1]).toMatchObject({ type: 'failed', id: 2, error: { kind: 'unknownLink' } });
    const before = frames.length;
    await wait(200);
    expect(frames.length).toBe(before);
    send({ type: 'control', id: 3, command: { type: 'play' } });
    expect(replies[2]).toMatchObject({ type: 'failed', error: { kind: 'noSolver' } });
    // A good program loads again afterwards.
    send({ type: 'loadProgram', id: 4, urdf: urdf(), program: allParts(pandaKeyframes()) });
    expect(replies[3]).toMatchObject({ type: 'programLoaded', id: 4 });
  });

  it('drops its program on unloadProgram: no more frames, no play, until a program loads again', async () => {
    const { replies, frames, send } = start();
    send({ type: 'loadProgram', id: 1, urdf: urdf(), program: allParts(pandaKeyframes()) });
    send({ type: 'control', id: 2, command: { type: 'play' } });
    await wait(200);
    send({ type: 'unloadProgram', id: 3 });
    expect(replies[2]).toEqual({ type: 'programUnloaded', id: 3 });
    const before = frames.length;
    await wait(200);
    expect(frames.length).toBe(before);
    send({ type: 'control', id: 4, command: { type: 'play' } });
    expect(replies[3]).toMatchObject({ type: 'failed', id: 4, error: { kind: 'noSolver' } });
    send({ type: 'loadProgram', id: 5, urdf: urdf(), program: allParts(pandaKeyframes()) });
    expect(replies[4]).toMatchObject({ type: 'programLoaded', id: 5, status: { mode: 'preview' } });
  });

  it('reports commands before a program is loaded as errors', () => {
    const { replies, send } = start();
    send({ type: 'control', id: 1, command: { type: 'play' } });
    expect(replies[0]).toMatchObject({ type: 'failed', id: 1, error: { kind: 'noSolver' } });
  });
});
