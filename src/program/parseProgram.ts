// Import: text of a `*.brio.json` file → a Program, or every problem with its JSON path and reason.
import { formatPath, zodIssues, type FileIssue } from './issues';
import { migrate } from './migrations';
import { programSchema, rememberSoundStates, structureIssues } from './schema';
import { PROGRAM_FORMAT, type Program } from './types';

export type ParseResult = { ok: true; program: Program; migratedFrom: number | null } | { ok: false; issues: FileIssue[] };

/** Deepest nesting a file may have (a program needs about 8). */
const MAX_DEPTH = 64;

/** The path of the first value nested deeper than `max`, or null; iterative, so any depth is safe. */
function deeperThan(root: unknown, max: number): string | null {
  const stack: { v: unknown; depth: number; path: (string | number)[] }[] = [{ v: root, depth: 0, path: [] }];
  while (stack.length > 0) {
    const { v, depth, path } = stack.pop()!;
    if (v === null || typeof v !== 'object') continue;
    if (depth >= max) return formatPath(path.slice(0, 8));
    for (const [k, child] of Object.entries(v))
      stack.push({ v: child, depth: depth + 1, path: depth < 8 ? [...path, Array.isArray(v) ? Number(k) : k] : path });
  }
  return null;
}

/** A short excerpt of a value for messages (never the whole of a large input). */
function excerpt(v: unknown): string {
  const text = JSON.stringify(v) ?? String(v);
  return text.length > 60 ? `${text.slice(0, 60)}…` : text;
}

/** Checks an already-parsed JSON value (format, version, migrations, then the schema). */
export function parseProgramValue(raw: unknown): ParseResult {
  const result = checkValue(raw);
  return result.ok
    ? result
    : {
        ok: false,
        issues: result.issues.map((i) => ({ path: i.path.slice(0, 200), message: i.message.length > 300 ? `${i.message.slice(0, 300)}…` : i.message })),
      };
}

function checkValue(raw: unknown): ParseResult {
  const tooDeep = deeperThan(raw, MAX_DEPTH);
  if (tooDeep !== null)
    return { ok: false, issues: [{ path: tooDeep, message: `is nested more than ${MAX_DEPTH} levels deep; a program file needs about 8` }] };
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw))
    return { ok: false, issues: [{ path: '$', message: 'a program file holds one JSON object' }] };
  const doc = raw as Record<string, unknown>;
  if (doc.format !== PROGRAM_FORMAT)
    return { ok: false, issues: [{ path: '$.format', message: `must be "${PROGRAM_FORMAT}" (found ${excerpt(doc.format)}): this is not a Brio program` }] };
  const migrated = migrate(doc);
  if ('issues' in migrated) return { ok: false, issues: migrated.issues };
  const parsed = programSchema.safeParse(migrated.value);
  if (!parsed.success) {
    // The schema checks structure only on a well-typed program: add those problems here, so one import lists them all.
    const issues = zodIssues(parsed.error);
    const seen = new Set(issues.map((i) => `${i.path} ${i.message}`));
    for (const s of structureIssues(migrated.value)) {
      const issue = { path: formatPath(s.path), message: s.message };
      if (!seen.has(`${issue.path} ${issue.message}`)) issues.push(issue);
    }
    return { ok: false, issues };
  }
  const from = doc.version as number;
  rememberSoundStates(parsed.data.states);
  return { ok: true, program: parsed.data as Program, migratedFrom: from === parsed.data.version ? null : from };
}

/** Parses the text of a program file. */
export function parseProgram(text: string): ParseResult {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    return { ok: false, issues: [{ path: '$', message: `not valid JSON: ${(e as Error).message.slice(0, 200)}` }] };
  }
  try {
    return parseProgramValue(raw);
  } catch (e) {
    // Never thrown for any file the fuzz suite has made; kept so that an import can never crash the studio.
    return { ok: false, issues: [{ path: '$', message: `the file could not be checked: ${String((e as Error)?.message ?? e).slice(0, 200)}` }] };
  }
}
