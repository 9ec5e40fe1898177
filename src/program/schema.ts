// The zod schema of the Program format (version 1): the single definition that import checks and
// that `public/brio-program.schema.json` is generated from. Structural rules (unique ids, one Power
// On, transitions between existing states, goal types matching behaviours) are checked here too.
import { z } from 'zod';
import { SOLVER_LIMITS } from '../solver/limits';
import type { ObjectiveKindName } from '../solver/types';
import { BEHAVIORS, type BehaviorParam } from './behaviors';
import { BASELINE } from './compile';
import { PRIORITIES, PROGRAM_FORMAT, PROGRAM_VERSION } from './types';

const { maxCoordinate, maxWeight, maxFrequency } = SOLVER_LIMITS;
const num = z.number().finite().min(-maxCoordinate).max(maxCoordinate);
const nonNeg = num.nonnegative();
const positive = num.positive();
const weight = z.number().finite().nonnegative().max(maxWeight);
const name = z.string().trim().min(1, 'must not be empty');
/** Ids key plain objects when the program is compiled: the names objects inherit are refused. */
const RESERVED_IDS = new Set(['__proto__', 'constructor', 'prototype', 'toString', 'valueOf', 'hasOwnProperty']);
const id = name.max(200, 'must be at most 200 characters').refine((v) => !RESERVED_IDS.has(v), 'is a reserved word; choose another id');
const vec3 = z.tuple([num, num, num]);
const size3 = z.tuple([nonNeg, nonNeg, nonNeg]);
const quat = z.tuple([num, num, num, num]).refine((q) => Math.hypot(...q) > 1e-9, 'a rotation quaternion must not be all zeros');

export const goalSchema = z.discriminatedUnion('type', [
  z.strictObject({ type: z.literal('Translation'), value: vec3 }),
  z.strictObject({ type: z.literal('Rotation'), value: quat }),
  z.strictObject({ type: z.literal('Scalar'), value: num }),
  z.strictObject({ type: z.literal('Size'), value: size3 }),
  z.strictObject({ type: z.literal('Ellipse'), translation: vec3, rotation: quat, size: size3 }),
  z.strictObject({ type: z.literal('RotationRange'), rotation: quat, delta: nonNeg }),
  z.strictObject({ type: z.literal('ScalarRange'), value: num, delta: nonNeg }),
]);

const paramSchema: Record<BehaviorParam['type'], z.ZodType> = {
  link: name,
  joint: name,
  frequency: positive.max(maxFrequency),
  flag: z.boolean().optional(),
};

function behaviorVariant(kind: ObjectiveKindName) {
  const shape: Record<string, z.ZodType> = { kind: z.literal(kind) };
  for (const p of BEHAVIORS[kind].params) shape[p.key] = paramSchema[p.type];
  return z.strictObject(shape);
}

const kinds = Object.keys(BEHAVIORS) as ObjectiveKindName[];
export const behaviorSchema = z.discriminatedUnion(
  'kind',
  kinds.map(behaviorVariant) as unknown as [ReturnType<typeof behaviorVariant>, ...ReturnType<typeof behaviorVariant>[]],
);

const propertySchema = z.strictObject({
  type: z.literal('property'),
  id,
  name: z.string(),
  behavior: behaviorSchema,
  goal: goalSchema.optional(),
  weightOverride: weight.nullable().optional(),
  muted: z.boolean().optional(),
});

const groupSchema = z.strictObject({
  type: z.literal('group'),
  id,
  name: z.string(),
  priority: z.enum(PRIORITIES),
  items: z.array(propertySchema),
  muted: z.boolean().optional(),
});

export const stateSchema = z.strictObject({
  id,
  name: z.string(),
  kind: z.enum(['powerOn', 'state', 'powerOff']),
  position: z.strictObject({ x: z.number().finite(), y: z.number().finite() }),
  collapsed: z.boolean().optional(),
  items: z.array(z.discriminatedUnion('type', [propertySchema, groupSchema])),
});

const triggerSchema = z.discriminatedUnion('type', [
  z.strictObject({ type: z.literal('event'), label: name }),
  z.strictObject({ type: z.literal('timer'), seconds: z.number().finite().positive().max(SOLVER_LIMITS.maxTime) }),
]);

const transitionSchema = z.strictObject({ id, from: name, to: name, trigger: triggerSchema, blend: nonNeg });

const robotSchema = z.union([
  z.strictObject({ preset: name }),
  z.strictObject({ urdf: z.string().includes('<robot', { message: 'must be URDF text containing <robot>' }), name: name }),
]);

const rootBound = z.strictObject({ value: num, delta: nonNeg });
const transformSchema = z.strictObject({ translation: vec3, rotation: quat });
const shapeBase = { name, frame: name, pose: transformSchema };
export const shapeSchema = z.discriminatedUnion('type', [
  z.strictObject({ ...shapeBase, type: z.literal('Box'), size: size3 }),
  z.strictObject({ ...shapeBase, type: z.literal('Sphere'), radius: positive }),
  z.strictObject({ ...shapeBase, type: z.literal('Cylinder'), radius: positive, length: positive }),
  z.strictObject({ ...shapeBase, type: z.literal('Capsule'), radius: positive, length: positive }),
  z.strictObject({ ...shapeBase, type: z.literal('ConvexHull'), points: z.array(vec3).min(4, 'a convex hull needs at least 4 points') }),
]);

export const programObjectSchema = z.strictObject({
  format: z.literal(PROGRAM_FORMAT),
  version: z.literal(PROGRAM_VERSION),
  name: z.string(),
  robot: robotSchema,
  rootBounds: z.tuple([rootBound, rootBound, rootBound, rootBound, rootBound, rootBound]),
  environment: z.array(shapeSchema),
  states: z.array(stateSchema),
  transitions: z.array(transitionSchema),
  settings: z.strictObject({ seed: z.number().int().nonnegative() }),
});

/** The program with its states unchecked inside: the live validator checks each state on its own. */
export const programShellSchema = programObjectSchema.extend({ states: z.array(z.unknown()) });

type Path = (string | number)[];
export type StructureIssue = { path: Path; message: string };

/**
 * Each state's schema problems (paths inside the state), kept per state object: an edit replaces
 * only the objects it changes, so the live check of a large program re-parses the state edited.
 */
const checkedStates = new WeakMap<object, StructureIssue[]>();

/** A failed parse's issues as paths and messages. */
export const issuesOf = (error: z.ZodError): StructureIssue[] => error.issues.map((i) => ({ path: i.path as Path, message: i.message }));

export function stateIssues(state: unknown): StructureIssue[] {
  const known = typeof state === 'object' && state !== null ? checkedStates.get(state) : undefined;
  if (known) return known;
  const parsed = stateSchema.safeParse(state);
  const found = parsed.success ? [] : issuesOf(parsed.error);
  if (typeof state === 'object' && state !== null) checkedStates.set(state, found);
  return found;
}

/** The states of a program that passed `programSchema` as a whole: known sound, not parsed again. */
export function rememberSoundStates(states: readonly object[]) {
  for (const s of states) checkedStates.set(s, []);
}

const list = (v: unknown): unknown[] => (Array.isArray(v) ? v : []);
const field = (v: unknown, key: string): unknown =>
  v !== null && typeof v === 'object' && Object.hasOwn(v, key) ? (v as Record<string, unknown>)[key] : undefined;

/** A check that ids are unique: call it with each id and where it is (the path is made only for a duplicate). */
function uniqueIds(what: string, out: StructureIssue[]) {
  const seen = new Set<string>();
  return (id: unknown, path: () => Path) => {
    if (typeof id !== 'string') return;
    if (seen.has(id)) out.push({ path: path(), message: `duplicate ${what} id "${id.slice(0, 80)}"` });
    seen.add(id);
  };
}

/** A property's goal against what its behaviour takes. */
function goalIssues(prop: unknown, path: () => Path, out: StructureIssue[]) {
  const behaviorKind = field(field(prop, 'behavior'), 'kind');
  if (typeof behaviorKind !== 'string' || !Object.hasOwn(BEHAVIORS, behaviorKind)) return;
  const want = BEHAVIORS[behaviorKind as ObjectiveKindName].goalType;
  const goal = field(prop, 'goal');
  const goalType = field(goal, 'type');
  if (want && goal === undefined) out.push({ path: [...path(), 'goal'], message: `${behaviorKind} needs a ${want} goal` });
  if (goal !== undefined && typeof goalType === 'string' && goalType !== want)
    out.push({
      path: [...path(), 'goal', 'type'],
      message: want ? `${behaviorKind} takes a ${want} goal, not ${goalType.slice(0, 40)}` : `${behaviorKind} takes no goal`,
    });
}

/** What one state brings to the structural rules (paths inside the state): its items' ids, its own problems, its property count. */
type StateStructure = { itemIds: [id: unknown, path: Path][]; issues: StructureIssue[]; properties: number };

/** Each state's part of the structural rules, kept per state object, as its schema problems are (`stateIssues`). */
const stateStructures = new WeakMap<object, StateStructure>();

function stateStructure(s: unknown): StateStructure {
  const known = typeof s === 'object' && s !== null ? stateStructures.get(s) : undefined;
  if (known) return known;
  const found: StateStructure = { itemIds: [], issues: [], properties: 0 };
  const kind = field(s, 'kind');
  const items = list(field(s, 'items'));
  if ((kind === 'powerOn' || kind === 'powerOff') && items.length > 0)
    found.issues.push({ path: ['items'], message: `${kind === 'powerOn' ? 'Power On' : 'Power Off'} holds no properties` });
  items.forEach((item, ii) => {
    found.itemIds.push([field(item, 'id'), ['items', ii, 'id']]);
    if (field(item, 'type') !== 'group') {
      found.properties++;
      return goalIssues(item, () => ['items', ii], found.issues);
    }
    list(field(item, 'items')).forEach((c, ci) => {
      found.itemIds.push([field(c, 'id'), ['items', ii, 'items', ci, 'id']]);
      found.properties++;
      goalIssues(c, () => ['items', ii, 'items', ci], found.issues);
    });
  });
  if (typeof s === 'object' && s !== null) stateStructures.set(s, found);
  return found;
}

/**
 * How many items carry each id, over the states of the last call, kept between calls: an edit of one
 * state re-counts that state's items alone, where a pass over every id of a 2 000-property program
 * took a millisecond and half a megabyte of garbage per edit.
 */
class ItemIdCount {
  private parts = new Set<StateStructure>();
  private readonly counts = new Map<string, number>();
  /** Ids carried by more than one item. */
  private repeated = 0;

  /** Whether some id is carried by more than one of the items of `parts`. */
  repeats(parts: readonly StateStructure[]): boolean {
    const next = new Set(parts);
    for (const part of this.parts) if (!next.has(part)) this.count(part, -1);
    for (const part of next) if (!this.parts.has(part)) this.count(part, 1);
    this.parts = next;
    // the same state object twice in the list: its items counted once here, but twice in the program
    return this.repeated > 0 || next.size !== parts.length;
  }

  private count(part: StateStructure, by: 1 | -1) {
    for (const [id] of part.itemIds) {
      if (typeof id !== 'string') continue;
      const before = this.counts.get(id) ?? 0;
      const after = before + by;
      if (after === 0) this.counts.delete(id);
      else this.counts.set(id, after);
      if (before === 1 && after === 2) this.repeated++;
      else if (before === 2 && after === 1) this.repeated--;
    }
  }
}

const itemIdCount = new ItemIdCount();

/**
 * The structural rules (unique ids, one Power On, goal types, transitions between existing states),
 * checked on whatever parts of the value have the right shape, so that an import lists these
 * problems together with the type errors, in one pass. What each state brings is kept per state
 * object (`stateStructure`): after an edit of a 2 000-property program only the edited state is
 * walked again, and the rest is a pass over the ids.
 */
export function structureIssues(p: unknown): StructureIssue[] {
  const out: StructureIssue[] = [];
  const states = list(field(p, 'states'));
  const transitions = list(field(p, 'transitions'));
  const parts = states.map(stateStructure);
  const stateId = uniqueIds('state', out);
  states.forEach((s, i) => stateId(field(s, 'id'), () => ['states', i, 'id']));
  const transitionId = uniqueIds('transition', out);
  transitions.forEach((t, i) => transitionId(field(t, 'id'), () => ['transitions', i, 'id']));
  if (itemIdCount.repeats(parts)) {
    // some id is on more than one item: the pass that says where
    const itemId = uniqueIds('property or group', out);
    parts.forEach((part, si) => {
      for (const [id, path] of part.itemIds) itemId(id, () => ['states', si, ...path]);
    });
  }
  const shapeName = uniqueIds('shape', out);
  list(field(p, 'environment')).forEach((s, i) => shapeName(field(s, 'name'), () => ['environment', i, 'name']));

  const powerOns = states.filter((s) => field(s, 'kind') === 'powerOn').length;
  if (powerOns !== 1) out.push({ path: ['states'], message: `a program needs exactly one Power On state (found ${powerOns})` });
  let properties = 0;
  parts.forEach((part, si) => {
    properties += part.properties;
    for (const issue of part.issues) out.push({ path: ['states', si, ...issue.path], message: issue.message });
  });
  // Every property is one solver objective, besides the baselines: more than the solver takes
  // could be opened but never played.
  const baselines = Object.keys(BASELINE).length;
  const maxProperties = SOLVER_LIMITS.maxObjectives - baselines;
  if (properties > maxProperties)
    out.push({
      path: ['states'],
      message: `the program has ${properties} properties; the solver takes at most ${maxProperties} (one objective each, besides its own ${baselines})`,
    });
  const stateIds = new Set(states.map((s) => field(s, 'id')).filter((id) => typeof id === 'string'));
  transitions.forEach((t, ti) => {
    for (const end of ['from', 'to'] as const) {
      const id = field(t, end);
      if (typeof id === 'string' && !stateIds.has(id)) out.push({ path: ['transitions', ti, end], message: `no state with id "${id.slice(0, 80)}"` });
    }
  });
  return out;
}

export const programSchema = programObjectSchema.superRefine((p, ctx) => {
  for (const issue of structureIssues(p)) ctx.addIssue({ code: 'custom', path: issue.path, message: issue.message });
});
