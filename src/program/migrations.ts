// Older program versions, and how each migrates one step forward. One migration per version; each
// checks its own input shape first, so a broken old file reports JSON paths in its own terms.
import { z } from 'zod';
import { zodIssues, type FileIssue } from './issues';
import { PROGRAM_FORMAT, PROGRAM_VERSION } from './types';

/**
 * Version 0, the "legacy" shape (before settings, root bounds, environment and blends existed):
 * the robot is a bare preset id, a state's layout is flat `x`/`y` and its items are `properties`,
 * and a transition has either `event` (a label) or `after` (seconds).
 */
export const legacyV0Schema = z.strictObject({
  format: z.literal(PROGRAM_FORMAT),
  version: z.literal(0),
  name: z.string(),
  robot: z.string().min(1),
  states: z.array(z.looseObject({ id: z.string(), name: z.string(), kind: z.string(), x: z.number(), y: z.number(), properties: z.array(z.unknown()) })),
  transitions: z.array(
    z
      .strictObject({ id: z.string(), from: z.string(), to: z.string(), event: z.string().optional(), after: z.number().optional() })
      .refine((t) => (t.event === undefined) !== (t.after === undefined), 'a version 0 transition has exactly one of "event" or "after"'),
  ),
});

/** Blend given to transitions that had none (version 0 jumped at once; a short blend looks better). */
export const MIGRATED_BLEND = 0.3;

function v0ToV1(raw: unknown): { value: unknown } | { issues: FileIssue[] } {
  const parsed = legacyV0Schema.safeParse(raw);
  if (!parsed.success) return { issues: zodIssues(parsed.error) };
  const v0 = parsed.data;
  return {
    value: {
      format: PROGRAM_FORMAT,
      version: 1,
      name: v0.name,
      robot: { preset: v0.robot },
      rootBounds: Array.from({ length: 6 }, () => ({ value: 0, delta: 0 })),
      environment: [],
      states: v0.states.map(({ x, y, properties, ...rest }) => ({ ...rest, position: { x, y }, items: properties })),
      transitions: v0.transitions.map((t) => ({
        id: t.id,
        from: t.from,
        to: t.to,
        trigger: t.event !== undefined ? { type: 'event', label: t.event } : { type: 'timer', seconds: t.after },
        blend: MIGRATED_BLEND,
      })),
      settings: { seed: 0 },
    },
  };
}

/** MIGRATIONS[v] turns a version-v document into version v + 1. */
const MIGRATIONS: Record<number, (raw: unknown) => { value: unknown } | { issues: FileIssue[] }> = { 0: v0ToV1 };

/** Brings a parsed document with a `version` up to the current version (validation comes after). */
export function migrate(raw: Record<string, unknown>): { value: unknown } | { issues: FileIssue[] } {
  const version = raw.version;
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 0)
    return { issues: [{ path: '$.version', message: `must be a whole number version (found ${JSON.stringify(version)})` }] };
  if (version > PROGRAM_VERSION)
    return { issues: [{ path: '$.version', message: `version ${version} was made by a newer Brio; this one reads up to version ${PROGRAM_VERSION}` }] };
  let doc: unknown = raw;
  for (let v = version; v < PROGRAM_VERSION; v++) {
    const step = MIGRATIONS[v](doc);
    if ('issues' in step) return { issues: step.issues.map((i) => ({ ...i, message: `(version ${v} file) ${i.message}` })) };
    doc = step.value;
  }
  return { value: doc };
}
