// Import: text of a `*.brio.json` file → a Program, or every problem with its JSON path and reason.
import { zodIssues, type FileIssue } from './issues';
import { migrate } from './migrations';
import { programSchema } from './schema';
import { PROGRAM_FORMAT, type Program } from './types';

export type ParseResult = { ok: true; program: Program; migratedFrom: number | null } | { ok: false; issues: FileIssue[] };

/** Checks an already-parsed JSON value (format, version, migrations, then the schema). */
export function parseProgramValue(raw: unknown): ParseResult {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw))
    return { ok: false, issues: [{ path: '$', message: 'a program file holds one JSON object' }] };
  const doc = raw as Record<string, unknown>;
  if (doc.format !== PROGRAM_FORMAT)
    return { ok: false, issues: [{ path: '$.format', message: `must be "${PROGRAM_FORMAT}" (found ${JSON.stringify(doc.format)}): this is not a Brio program` }] };
  const migrated = migrate(doc);
  if ('issues' in migrated) return { ok: false, issues: migrated.issues };
  const parsed = programSchema.safeParse(migrated.value);
  if (!parsed.success) return { ok: false, issues: zodIssues(parsed.error) };
  const from = doc.version as number;
  return { ok: true, program: parsed.data as Program, migratedFrom: from === parsed.data.version ? null : from };
}

/** Parses the text of a program file. */
export function parseProgram(text: string): ParseResult {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    return { ok: false, issues: [{ path: '$', message: `not valid JSON: ${(e as Error).message}` }] };
  }
  return parseProgramValue(raw);
}
