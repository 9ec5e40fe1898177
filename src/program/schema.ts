// The zod schema of the Program format (version 1): the single definition that import checks and
// that `public/brio-program.schema.json` is generated from. Structural rules (unique ids, one Power
// On, transitions between existing states, goal types matching behaviours) are checked here too.
import { z } from 'zod';
import type { ObjectiveKindName } from '../solver/types';
import { BEHAVIORS, type BehaviorParam } from './behaviors';
import { PRIORITIES, PROGRAM_FORMAT, PROGRAM_VERSION } from './types';

const num = z.number().finite();
const nonNeg = num.nonnegative();
const positive = num.positive();
const name = z.string().trim().min(1, 'must not be empty');
const vec3 = z.tuple([num, num, num]);
const size3 = z.tuple([nonNeg, nonNeg, nonNeg]);
const quat = z
  .tuple([num, num, num, num])
  .refine((q) => Math.hypot(...q) > 1e-9, 'a rotation quaternion must not be all zeros');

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
  frequency: positive,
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
  id: name,
  name: z.string(),
  behavior: behaviorSchema,
  goal: goalSchema.optional(),
  weightOverride: nonNeg.nullable().optional(),
  muted: z.boolean().optional(),
});

const groupSchema = z.strictObject({
  type: z.literal('group'),
  id: name,
  name: z.string(),
  priority: z.enum(PRIORITIES),
  items: z.array(propertySchema),
  muted: z.boolean().optional(),
});

const stateSchema = z.strictObject({
  id: name,
  name: z.string(),
  kind: z.enum(['powerOn', 'state', 'powerOff']),
  position: z.strictObject({ x: num, y: num }),
  collapsed: z.boolean().optional(),
  items: z.array(z.discriminatedUnion('type', [propertySchema, groupSchema])),
});

const triggerSchema = z.discriminatedUnion('type', [
  z.strictObject({ type: z.literal('event'), label: name }),
  z.strictObject({ type: z.literal('timer'), seconds: positive }),
]);

const transitionSchema = z.strictObject({ id: name, from: name, to: name, trigger: triggerSchema, blend: nonNeg });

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
  z.strictObject({ ...shapeBase, type: z.literal('Capsule'), radius: positive, length: nonNeg }),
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

type Ctx = z.RefinementCtx;

function checkUnique(ids: { id: string; path: (string | number)[] }[], what: string, ctx: Ctx) {
  const seen = new Set<string>();
  for (const { id, path } of ids) {
    if (seen.has(id)) ctx.addIssue({ code: 'custom', path, message: `duplicate ${what} id "${id}"` });
    seen.add(id);
  }
}

function checkStructure(p: z.infer<typeof programObjectSchema>, ctx: Ctx) {
  checkUnique(p.states.map((s, i) => ({ id: s.id, path: ['states', i, 'id'] })), 'state', ctx);
  checkUnique(p.transitions.map((t, i) => ({ id: t.id, path: ['transitions', i, 'id'] })), 'transition', ctx);
  const itemIds: { id: string; path: (string | number)[] }[] = [];
  p.states.forEach((s, si) =>
    s.items.forEach((item, ii) => {
      itemIds.push({ id: item.id, path: ['states', si, 'items', ii, 'id'] });
      if (item.type === 'group') item.items.forEach((c, ci) => itemIds.push({ id: c.id, path: ['states', si, 'items', ii, 'items', ci, 'id'] }));
    }),
  );
  checkUnique(itemIds, 'property or group', ctx);
  checkUnique(p.environment.map((s, i) => ({ id: s.name, path: ['environment', i, 'name'] })), 'shape', ctx);

  const powerOns = p.states.filter((s) => s.kind === 'powerOn').length;
  if (powerOns !== 1) ctx.addIssue({ code: 'custom', path: ['states'], message: `a program needs exactly one Power On state (found ${powerOns})` });
  p.states.forEach((s, si) => {
    if (s.kind !== 'state' && s.items.length > 0)
      ctx.addIssue({ code: 'custom', path: ['states', si, 'items'], message: `${s.kind === 'powerOn' ? 'Power On' : 'Power Off'} holds no properties` });
    s.items.forEach((item, ii) => {
      const props = item.type === 'property' ? [{ prop: item, path: ['states', si, 'items', ii] }] : item.items.map((c, ci) => ({ prop: c, path: ['states', si, 'items', ii, 'items', ci] }));
      for (const { prop, path } of props) {
        const kind = prop.behavior.kind as ObjectiveKindName;
        const want = BEHAVIORS[kind].goalType;
        if (want && !prop.goal) ctx.addIssue({ code: 'custom', path: [...path, 'goal'], message: `${kind} needs a ${want} goal` });
        if (prop.goal && prop.goal.type !== want)
          ctx.addIssue({ code: 'custom', path: [...path, 'goal', 'type'], message: want ? `${kind} takes a ${want} goal, not ${prop.goal.type}` : `${kind} takes no goal` });
      }
    });
  });
  const stateIds = new Set(p.states.map((s) => s.id));
  p.transitions.forEach((t, ti) => {
    for (const end of ['from', 'to'] as const)
      if (!stateIds.has(t[end])) ctx.addIssue({ code: 'custom', path: ['transitions', ti, end], message: `no state with id "${t[end]}"` });
  });
}

export const programSchema = programObjectSchema.superRefine(checkStructure);
