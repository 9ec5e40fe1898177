// TypeScript mirror of the Rust solver's inputs and outputs (brio-core, via the brio-wasm facade).
// Units: metres, radians, seconds. Quaternions [x, y, z, w]. Robot base frame, Z up.

export type Vec3 = [number, number, number];
export type Quat = [number, number, number, number];
export type Transform = { translation: Vec3; rotation: Quat };

export type Goal =
  | { type: 'Translation'; value: Vec3 }
  | { type: 'Rotation'; value: Quat }
  | { type: 'Scalar'; value: number }
  | { type: 'Size'; value: Vec3 }
  | { type: 'Ellipse'; translation: Vec3; rotation: Quat; size: Vec3 }
  | { type: 'RotationRange'; rotation: Quat; delta: number }
  | { type: 'ScalarRange'; value: number; delta: number };

export type GoalType = Goal['type'];

/** An objective as the solver builds it; `kind` picks the Behavior Property. */
export type ObjectiveSpec = {
  name: string;
  weight?: number;
  goal?: Goal;
} & ObjectiveKind;

/**
 * Which Behavior Property, with its parameters. Goal types: see `BEHAVIORS` in `src/program/behaviors.ts`.
 * Link and joint names are resolved when the solver is built (unknown names are errors).
 */
export type ObjectiveKind =
  // Basic
  | { kind: 'CollisionAvoidance' }
  | { kind: 'JointLimits' }
  | { kind: 'JointVelocityMinimization' }
  | { kind: 'JointAccelerationMinimization' }
  | { kind: 'JointJerkMinimization' }
  | { kind: 'OriginVelocityMinimization' }
  | { kind: 'OriginAccelerationMinimization' }
  | { kind: 'OriginJerkMinimization' }
  | { kind: 'SmoothnessMacro'; joints?: boolean; origin?: boolean; links?: boolean }
  // Bounding
  | { kind: 'PositionBounding'; link: string }
  | { kind: 'OrientationBounding'; link: string }
  | { kind: 'JointBounding'; joint: string }
  // Matching
  | { kind: 'PositionMatch'; link: string }
  | { kind: 'OrientationMatch'; link: string }
  | { kind: 'JointMatch'; joint: string }
  | { kind: 'DistanceMatch'; link1: string; link2: string }
  // Mirroring
  | { kind: 'PositionMirroring'; link1: string; link2: string }
  | { kind: 'OrientationMirroring'; link1: string; link2: string }
  | { kind: 'JointMirroring'; joint1: string; joint2: string }
  // Liveliness (frequency in cycles per second; the goal is the amplitude)
  | { kind: 'PositionLiveliness'; link: string; frequency: number }
  | { kind: 'OrientationLiveliness'; link: string; frequency: number }
  | { kind: 'JointLiveliness'; joint: string; frequency: number }
  | { kind: 'RelativeMotionLiveliness'; link1: string; link2: string; frequency: number }
  // Force
  | { kind: 'Gravity'; link: string }
  // Extend-level worked example
  | { kind: 'CenterOfMass' };

export type ObjectiveKindName = ObjectiveKind['kind'];

/**
 * A collision shape given to the solver: attached to the world (`frame: 'world'`) or to a link
 * (`frame: <link name>`), placed by `pose` relative to that frame. Cylinders and capsules run along
 * the shape's local Z axis (as in URDF). Box `size` is the full edge lengths; cylinder `length` is
 * the full height; capsule `length` is the straight part between the two hemispheres.
 */
export type ShapeSpec = { name: string; frame: string; pose: Transform } & (
  | { type: 'Box'; size: Vec3 }
  | { type: 'Sphere'; radius: number }
  | { type: 'Cylinder'; radius: number; length: number }
  | { type: 'Capsule'; radius: number; length: number }
  | { type: 'ConvexHull'; points: Vec3[] }
);

/** Changes to the collision world on a solve. A shape added at run time equals one given at construction. */
export type ShapeUpdate =
  | { op: 'add'; shape: ShapeSpec }
  | { op: 'move'; name: string; pose: Transform }
  | { op: 'delete'; name: string };

export type RootBound = { value: number; delta: number };

/** Collision distances in metres (defaults: margin 0.05, selfMargin 0.01, reportDistance 0.1). */
export type CollisionSettings = {
  /** Link–environment pairs closer than this are pushed apart by CollisionAvoidance. */
  margin?: number;
  /** Link–link pairs closer than this are pushed apart. */
  selfMargin?: number;
  /** Pairs closer than this are listed in `SolverState.proximity` (on frames that ask for it). */
  reportDistance?: number;
};

/**
 * Defaults: maxIterations 100, tolerance 1e-6, seed 0, maxRetries 1. The seed drives every noise and
 * sampling source: the same inputs with the same seed give bit-identical states. `maxRetries`:
 * seeded restarts per escape search when a solve is stuck on an unchanged request (0 disables).
 */
export type SolveOptions = { maxIterations?: number; tolerance?: number; seed?: number; maxRetries?: number; collision?: CollisionSettings };

export type SolverConfig = {
  urdf: string;
  objectives: ObjectiveSpec[];
  /** x, y, z, roll, pitch, yaw; a fixed base when absent. */
  rootBounds?: [RootBound, RootBound, RootBound, RootBound, RootBound, RootBound];
  initialJoints?: Record<string, number>;
  /** Environment and extra link shapes at construction. */
  shapes?: ShapeSpec[];
  options?: SolveOptions;
};

export type SolveInput = {
  time: number;
  goals?: Record<string, Goal>;
  weights?: Record<string, number>;
  shapeUpdates?: ShapeUpdate[];
  /** List `SolverState.proximity` for this frame (default false: no distance queries, an empty list). */
  proximity?: boolean;
};

/** One link's pose in the world and relative to its parent link. */
export type LinkFrame = { link: string; world: Transform; local: Transform };

/** Why a link pair is not checked for self-collision. */
export type PairExclusion = 'sameRigidBody' | 'adjacent' | 'touchingAtHome' | 'alwaysTouching';

/** A pair of links that both have collision bodies (`Solver.collisionPairs()`). */
export type CollisionPair = { link1: string; link2: string; checked: boolean; excluded: PairExclusion | null };

/** The solver class of the wasm package (`solver-wasm/pkg`), as used from TypeScript. */
export type SolverApi = {
  solve(input: SolveInput): SolverState;
  /** Actuated joint names, the order of `jointValues` and of `forward`'s argument. */
  jointNames(): string[];
  objectiveNames(): string[];
  robotInfo(): RobotInfo;
  /** Link poses for these actuated joint values (root where the last solve left it); solves nothing, changes nothing. */
  forward(joints: Float64Array | number[]): LinkFrame[];
  /** Every link pair with collision bodies on both sides: checked, or why not. */
  collisionPairs(): CollisionPair[];
  free(): void;
};

export type SolverState = {
  time: number;
  /** Actuated joints, in `RobotInfo.jointNames` order. */
  jointValues: number[];
  joints: { name: string; value: number }[];
  origin: Transform;
  frames: LinkFrame[];
  /**
   * Only when the frame's input asked (`proximity: true`), else empty.
   * Checked pairs closer than `reportDistance`, one per pair of names (a link with all its shapes,
   * or a world shape): signed distance (negative = penetrating) and the closest points (world).
   */
  proximity: { shape1: string; shape2: string; distance: number; points: [Vec3, Vec3] }[];
  centerOfMass: Vec3;
  costs: { name: string; cost: number; weight: number }[];
  totalCost: number;
  iterations: number;
  converged: boolean;
};

export type JointInfo = {
  name: string;
  kind: 'revolute' | 'continuous' | 'prismatic' | 'fixed';
  parent: string;
  child: string;
  /** null when unbounded (continuous joints). */
  lower: number | null;
  upper: number | null;
  maxVelocity: number | null;
  actuated: boolean;
  mimics: string | null;
};

export type RobotInfo = {
  name: string;
  rootLink: string;
  links: string[];
  joints: JointInfo[];
  jointNames: string[];
};
