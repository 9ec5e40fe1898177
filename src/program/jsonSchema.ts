// The published JSON Schema of the Program format, generated from the zod schema (zod 4's
// z.toJSONSchema). Served by the app as /brio-program.schema.json; `jsonSchema.test.ts` keeps the
// committed file in sync (run it with BRIO_WRITE_SCHEMA=1 to rewrite the file).
import { z } from 'zod';
import { programObjectSchema } from './schema';
import { PROGRAM_VERSION } from './types';

export const SCHEMA_PATH = 'public/brio-program.schema.json';

export function programJsonSchema(): Record<string, unknown> {
  const generated = z.toJSONSchema(programObjectSchema, { target: 'draft-2020-12' }) as Record<string, unknown>;
  return {
    ...generated,
    $id: 'brio-program.schema.json',
    title: `Brio program, version ${PROGRAM_VERSION}`,
    description:
      'A Brio state program (*.brio.json). Units: metres, radians, seconds; quaternions [x, y, z, w]. ' +
      'Beyond this schema, Brio also checks: unique ids, exactly one Power On, Power On/Off hold no items, ' +
      'transitions name existing states, and each goal has the type its behaviour takes.',
  };
}
