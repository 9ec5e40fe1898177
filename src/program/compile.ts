// Compile: Program → CompiledProgram, the solver's objectives plus each state's weights and goals.
import type { Goal, ObjectiveSpec, Quat } from '../solver/types';
import { powerOnState, propertiesOf } from './items';
import type { CompiledProgram, CompiledState, Program, ProgramState } from './types';
import { inferWeights } from './weights';

/**
 * Objectives every program gets, in every state, under reserved names (no property id may start
 * with `__`):
 * - `__baseline_joint_limits`: JointLimits, weight 10 — keeps joints off their end stops even when
 *   no state asks for it (the solver also hard-bounds joints; this keeps them from grinding there).
 * - `__baseline_smoothness`: SmoothnessMacro (joints, origin, links), weight 10 — the reference's
 *   hidden smoothness term, so a state change never snaps.
 * - `__baseline_collision`: CollisionAvoidance, weight 20 — only when the environment has shapes or
 *   the robot has collision geometry (`robotHasCollision`).
 */
export const BASELINE = {
  jointLimits: { name: '__baseline_joint_limits', kind: 'JointLimits', weight: 10 },
  smoothness: { name: '__baseline_smoothness', kind: 'SmoothnessMacro', joints: true, origin: true, links: true, weight: 10 },
  collision: { name: '__baseline_collision', kind: 'CollisionAvoidance', weight: 20 },
} as const satisfies Record<string, ObjectiveSpec>;

export const RESERVED_PREFIX = '__';

export type CompileOptions = {
  /** Whether the robot's URDF has collision geometry (see `urdfHasCollision`). */
  robotHasCollision?: boolean;
};

export function urdfHasCollision(urdf: string): boolean {
  return /<collision[\s>]/.test(urdf);
}

export class CompileError extends Error {
  override name = 'CompileError';
}

function normalize(q: Quat): Quat {
  const n = Math.hypot(...q);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/** Goals as the solver takes them: quaternions normalised. */
export function solverGoal(goal: Goal): Goal {
  switch (goal.type) {
    case 'Rotation':
      return { type: 'Rotation', value: normalize(goal.value) };
    case 'Ellipse':
      return { ...goal, rotation: normalize(goal.rotation) };
    case 'RotationRange':
      return { ...goal, rotation: normalize(goal.rotation) };
    default:
      return goal;
  }
}

export function baselineObjectives(program: Program, options: CompileOptions): ObjectiveSpec[] {
  const specs: ObjectiveSpec[] = [{ ...BASELINE.jointLimits }, { ...BASELINE.smoothness }];
  if (program.environment.length > 0 || options.robotHasCollision) specs.push({ ...BASELINE.collision });
  return specs;
}

/**
 * One objective per property across all states, named by property id (weight 0 and its first goal
 * at construction); per state, the weights of the baselines (fixed) and of its own properties
 * (muted = 0, override wins), and the goals of its own properties. An objective absent from a
 * state's weights has weight 0 there: the size of a state stays its own, not the program's
 * (`PlaybackSession` sends the zeros the solver needs when a state is left).
 * Throws CompileError when the program has no Power On or uses a reserved name.
 */
export function compileProgram(program: Program, options: CompileOptions = {}): CompiledProgram {
  const initial = powerOnState(program);
  if (!initial) throw new CompileError('the program has no Power On state');
  const baseline = baselineObjectives(program, options);
  const objectives: ObjectiveSpec[] = [...baseline];
  const fixed = Object.fromEntries(baseline.map((o) => [o.name, o.weight ?? 0]));
  const fixedKey = JSON.stringify(fixed);
  const states: Record<string, CompiledState> = {};
  for (const state of program.states) {
    const part = compileState(state, fixed, fixedKey);
    for (const o of part.objectives) objectives.push(o);
    states[state.id] = part.compiled;
  }
  return {
    objectives,
    states,
    transitions: program.transitions,
    initialStateId: initial.id,
    shapes: program.environment,
    rootBounds: program.rootBounds,
    seed: program.settings.seed,
  };
}

/** A state's share of the compiled program: the objectives of its properties, and its weights and goals. */
type CompiledPart = { objectives: ObjectiveSpec[]; compiled: CompiledState; fixedKey: string };

/**
 * Each state's part, made once per state (program edits keep untouched states' objects, so
 * compiling a large program after an edit redoes the edited states only) and per set of baseline
 * weights. The parts are shared between compiled programs: nothing may change them.
 */
const compiledParts = new WeakMap<ProgramState, CompiledPart>();

function compileState(state: ProgramState, fixed: Record<string, number>, fixedKey: string): CompiledPart {
  const known = compiledParts.get(state);
  if (known && known.fixedKey === fixedKey) return known;
  const objectives: ObjectiveSpec[] = [];
  const goals: Record<string, Goal> = {};
  for (const property of propertiesOf(state)) {
    if (property.id.startsWith(RESERVED_PREFIX)) throw new CompileError(`property id "${property.id}" starts with the reserved "${RESERVED_PREFIX}"`);
    const goal = property.goal ? solverGoal(property.goal) : undefined;
    objectives.push({ ...property.behavior, name: property.id, weight: 0, ...(goal ? { goal } : {}) } as ObjectiveSpec);
    if (goal) goals[property.id] = goal;
  }
  const compiled = { id: state.id, name: state.name, kind: state.kind, weights: { ...fixed, ...inferWeights(state.items) }, goals };
  const part = { objectives, compiled, fixedKey };
  compiledParts.set(state, part);
  return part;
}
