// The page's end of the worker channel with a stand-in worker that rebuilds each load's program from
// its parts (as the real worker does): after an edit only new parts travel, and a worker started
// after a crash is sent every part.
import { describe, expect, it } from 'vitest';
import { compileProgram } from '../program/compile';
import { twoStateProgram } from '../program/testPrograms';
import type { Program } from '../program/types';
import { ProgramPartsReader } from './programParts';
import type { FromSolver, ToSolver } from './protocol';
import { SolverClient } from './SolverClient';

class StandInWorker {
  onmessage: ((ev: MessageEvent<FromSolver>) => void) | null = null;
  onerror: ((ev: ErrorEvent) => void) | null = null;
  readonly reader = new ProgramPartsReader();
  readonly loaded: { texts: number; program: unknown }[] = [];
  postMessage(msg: ToSolver) {
    if (msg.type !== 'loadProgram') return;
    const program = JSON.parse(this.reader.read(msg.program));
    this.loaded.push({ texts: msg.program.texts.length, program });
    const status = { mode: 'preview', previewStateId: null, speed: 1, rate: 60, playback: null, log: [] };
    queueMicrotask(() => this.onmessage?.({ data: { type: 'programLoaded', id: msg.id, robot: { jointNames: [] }, status } } as never));
  }
  terminate() {}
  crash() {
    this.onerror?.({ message: 'stand-in crash', preventDefault() {} } as ErrorEvent);
  }
}

const compile = (p: Program) => compileProgram(p, { robotHasCollision: true });
const asJson = (x: unknown) => JSON.parse(JSON.stringify(x));

describe('SolverClient program loads', () => {
  it('sends an edit’s parts only, and every part to a worker started after a crash', async () => {
    const workers: StandInWorker[] = [];
    const client = new SolverClient(() => {
      workers.push(new StandInWorker());
      return workers.at(-1) as unknown as Worker;
    });
    client.onWorkerError = () => {};
    const program = twoStateProgram();
    const first = compile(program);
    await client.loadProgram('<robot/>', first);
    const [on, reach, ...rest] = program.states;
    const edited = compile({ ...program, states: [on, { ...reach, name: 'Reach, edited' }, ...rest] });
    await client.loadProgram('<robot/>', edited);
    const [full, edit] = workers[0].loaded;
    expect(full.program).toEqual(asJson(first));
    expect(edit.program).toEqual(asJson(edited));
    expect(edit.texts).toBeLessThan(full.texts);

    workers[0].crash();
    await client.loadProgram('<robot/>', edited);
    expect(workers).toHaveLength(2);
    expect(workers[1].loaded[0].program).toEqual(asJson(edited));
    expect(workers[1].loaded[0].texts).toBe(full.texts);
    client.dispose();
  });
});
