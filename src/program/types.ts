// The Program: what a designer makes, as plain versioned JSON (`*.brio.json`). Pure data, no React.
// The single source of truth for the editor; the playback runtime reads it (compiled) and never
// writes back. Units: metres, radians, seconds; quaternions [x, y, z, w].
import type { Goal, ObjectiveKind, ObjectiveSpec, RootBound, ShapeSpec } from '../solver/types';

export const PROGRAM_FORMAT = 'brio.program';
export const PROGRAM_VERSION = 1;

/** Group priorities scale the weights of the properties inside a group. */
export const PRIORITIES = ['low', 'standard', 'high', 'critical'] as const;
export type Priority = (typeof PRIORITIES)[number];

/** One Behavior Property inside a state: which objective, its goal, and how it is weighted. */
export type PropertyItem = {
  type: 'property';
  /** Unique across the whole program; also the objective's name in the solver. */
  id: string;
  /** What the designer calls it. */
  name: string;
  behavior: ObjectiveKind;
  goal?: Goal;
  /** A weight the designer typed, replacing the inferred one. */
  weightOverride?: number | null;
  muted?: boolean;
};

/** A group of properties sharing a priority. Groups do not nest. */
export type GroupItem = {
  type: 'group';
  id: string;
  name: string;
  priority: Priority;
  items: PropertyItem[];
  muted?: boolean;
};

export type StateItem = PropertyItem | GroupItem;

export type StateKind = 'powerOn' | 'state' | 'powerOff';

export type ProgramState = {
  id: string;
  name: string;
  kind: StateKind;
  /** Canvas layout. */
  position: { x: number; y: number };
  collapsed?: boolean;
  /** Ordered: earlier items weigh more. Power On and Power Off hold none. */
  items: StateItem[];
};

/** Fires on a simulated event (`label`, e.g. "person approaches") or after `seconds` in the state. */
export type Trigger = { type: 'event'; label: string } | { type: 'timer'; seconds: number };

export type Transition = {
  id: string;
  from: string;
  to: string;
  trigger: Trigger;
  /** Seconds over which weights cross-fade and goals interpolate into the next state (≥ 0). */
  blend: number;
};

/** The robot a program uses: a preset from the catalog, or a URDF embedded in the file. */
export type ProgramRobot = { preset: string } | { urdf: string; name: string };

export type Program = {
  format: typeof PROGRAM_FORMAT;
  version: typeof PROGRAM_VERSION;
  name: string;
  robot: ProgramRobot;
  /** Base x, y, z, roll, pitch, yaw: value ± delta (all delta 0 = fixed base). */
  rootBounds: [RootBound, RootBound, RootBound, RootBound, RootBound, RootBound];
  /** Obstacles and extra collision shapes (frame 'world' or a link name). */
  environment: ShapeSpec[];
  states: ProgramState[];
  transitions: Transition[];
  settings: {
    /** Seed of the liveliness noise: same program and seed, same motion. */
    seed: number;
  };
};

/** One state after compilation: the solver goals and weights that make it up. */
export type CompiledState = {
  id: string;
  name: string;
  kind: StateKind;
  /** The baselines' and the state's own properties' weights; an objective absent here has weight 0 in this state. */
  weights: Record<string, number>;
  goals: Record<string, Goal>;
};

/**
 * A program as the runtime and solver use it: one solver holds every objective of every state
 * (named by property id); entering a state means changing weights and goals.
 */
export type CompiledProgram = {
  objectives: ObjectiveSpec[];
  states: Record<string, CompiledState>;
  transitions: Transition[];
  initialStateId: string;
  shapes: ShapeSpec[];
  rootBounds: Program['rootBounds'];
  seed: number;
};
