// Edits of the program's environment objects (obstacles attached to the world), as pure functions
// returning a new program or a refusal, applied through the program store (undoable).
import type { EditResult } from './stateEdits';
import type { Program } from './types';
import type { ShapeSpec, Transform, Vec3 } from '../solver/types';

export const ENVIRONMENT_KINDS = ['Box', 'Sphere', 'Cylinder', 'Capsule'] as const;
export type EnvironmentKind = (typeof ENVIRONMENT_KINDS)[number];

/** Where a new object appears: in front of the robot, within an arm's reach. */
export const NEW_SHAPE_POSE: Transform = { translation: [0.45, 0.35, 0.2], rotation: [0, 0, 0, 1] };

export function newShape(kind: EnvironmentKind, name: string, pose: Transform = NEW_SHAPE_POSE): ShapeSpec {
  switch (kind) {
    case 'Box':
      return { name, frame: 'world', pose, type: 'Box', size: [0.15, 0.15, 0.15] };
    case 'Sphere':
      return { name, frame: 'world', pose, type: 'Sphere', radius: 0.08 };
    case 'Cylinder':
      return { name, frame: 'world', pose, type: 'Cylinder', radius: 0.06, length: 0.3 };
    case 'Capsule':
      return { name, frame: 'world', pose, type: 'Capsule', radius: 0.05, length: 0.2 };
  }
}

/** The first free name `<kind> <n>` (lower case). */
export function freeShapeName(program: Program, kind: EnvironmentKind): string {
  const taken = new Set(program.environment.map((s) => s.name));
  for (let n = 1; ; n++) if (!taken.has(`${kind.toLowerCase()} ${n}`)) return `${kind.toLowerCase()} ${n}`;
}

export function addShape(program: Program, kind: EnvironmentKind, pose?: Transform): { program: Program; name: string } {
  const name = freeShapeName(program, kind);
  return { program: { ...program, environment: [...program.environment, newShape(kind, name, pose)] }, name };
}

function mapShape(program: Program, name: string, fn: (s: ShapeSpec) => ShapeSpec): EditResult {
  if (!program.environment.some((s) => s.name === name)) return { refused: `There is no object named "${name}".` };
  return { ...program, environment: program.environment.map((s) => (s.name === name ? fn(s) : s)) };
}

export const moveShape = (program: Program, name: string, pose: Transform): EditResult => mapShape(program, name, (s) => ({ ...s, pose }));

const MIN_SIZE = 0.005;
const finitePositive = (v: number) => Number.isFinite(v) && v >= MIN_SIZE;

/** Scales an object's dimensions by a gizmo's per-axis factors (radii by the larger of x and y). */
export function resizeShape(program: Program, name: string, factor: Vec3): EditResult {
  const shape = program.environment.find((s) => s.name === name);
  if (!shape) return { refused: `There is no object named "${name}".` };
  const radial = Math.max(Math.abs(factor[0]), Math.abs(factor[1]));
  let resized: ShapeSpec;
  switch (shape.type) {
    case 'Box':
      resized = { ...shape, size: shape.size.map((v, i) => v * Math.abs(factor[i])) as Vec3 };
      break;
    case 'Sphere':
      resized = { ...shape, radius: shape.radius * Math.max(radial, Math.abs(factor[2])) };
      break;
    case 'Cylinder':
    case 'Capsule':
      resized = { ...shape, radius: shape.radius * radial, length: shape.length * Math.abs(factor[2]) };
      break;
    default:
      return { refused: 'A convex hull cannot be resized here.' };
  }
  const dims = resized.type === 'Box' ? resized.size : resized.type === 'Sphere' ? [resized.radius] : [resized.radius, resized.length];
  if (!dims.every(finitePositive)) return { refused: `An object must be at least ${MIN_SIZE * 1000} mm in every dimension.` };
  return mapShape(program, name, () => resized);
}

export function removeShape(program: Program, name: string): EditResult {
  if (!program.environment.some((s) => s.name === name)) return { refused: `There is no object named "${name}".` };
  return { ...program, environment: program.environment.filter((s) => s.name !== name) };
}
