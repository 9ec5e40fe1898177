// The compiled program as the `loadProgram` message carries it: JSON text. Cloning one string into
// the worker costs the page far less than cloning the object graph of a large program (2 000
// objectives: ~5 ms a load, after every edit), and the text of each objective, state and
// transition is made once: compiling keeps the objects of the states an edit did not touch
// (`compileProgram`), so after an edit only its own parts are written again. Those objects never
// change once compiled.
import { jsonOnce } from '../program/jsonOnce';
import type { CompiledProgram } from '../program/types';

/** `JSON.stringify(program)` (its keys in another order), reusing the text of parts sent before. */
export function compiledProgramJson(program: CompiledProgram): string {
  const { objectives, states, transitions, ...rest } = program;
  const parts = [
    `"objectives":[${objectives.map(jsonOnce).join(',')}]`,
    `"states":{${Object.entries(states)
      .map(([id, state]) => `${JSON.stringify(id)}:${jsonOnce(state)}`)
      .join(',')}}`,
    `"transitions":[${transitions.map(jsonOnce).join(',')}]`,
    ...Object.entries(rest).flatMap(([key, value]) => (value === undefined ? [] : [`${JSON.stringify(key)}:${JSON.stringify(value)}`])),
  ];
  return `{${parts.join(',')}}`;
}
