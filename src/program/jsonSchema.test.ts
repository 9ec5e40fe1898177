import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { SCHEMA_PATH, programJsonSchema } from './jsonSchema';

const file = fileURLToPath(new URL(`../../${SCHEMA_PATH}`, import.meta.url));

describe('published JSON Schema', () => {
  it(`${SCHEMA_PATH} matches the zod schema`, () => {
    const text = `${JSON.stringify(programJsonSchema(), null, 2)}\n`;
    if (process.env.BRIO_WRITE_SCHEMA === '1') writeFileSync(file, text);
    expect(existsSync(file), `missing ${SCHEMA_PATH}: run BRIO_WRITE_SCHEMA=1 npx vitest run src/program/jsonSchema.test.ts`).toBe(true);
    expect(readFileSync(file, 'utf8'), 'out of date: run BRIO_WRITE_SCHEMA=1 npx vitest run src/program/jsonSchema.test.ts').toBe(text);
  });

  it('describes the format, the version and every state kind', () => {
    const schema = programJsonSchema() as { required: string[]; properties: Record<string, { const?: unknown }> };
    expect(schema.required).toEqual(expect.arrayContaining(['format', 'version', 'robot', 'rootBounds', 'environment', 'states', 'transitions', 'settings']));
    expect(schema.properties.format.const).toBe('brio.program');
    expect(JSON.stringify(schema)).toContain('"powerOff"');
  });
});
