// TypeScript mirror of the Rust solver's inputs and outputs (brio-core, via the brio-wasm facade).
// Units: metres, radians, seconds. Quaternions [x, y, z, w]. Robot base frame, Z up.

export type Vec3 = [number, number, number];
export type Quat = [number, number, number, number];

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

export type ObjectiveKind =
  | { kind: 'JointLimits' }
  | { kind: 'JointVelocityMinimization' }
  | { kind: 'PositionMatch'; link: string };

export type RootBound = { value: number; delta: number };

export type SolveOptions = { maxIterations?: number; tolerance?: number; seed?: number };

export type SolverConfig = {
  urdf: string;
  objectives: ObjectiveSpec[];
  /** x, y, z, roll, pitch, yaw; a fixed base when absent. */
  rootBounds?: [RootBound, RootBound, RootBound, RootBound, RootBound, RootBound];
  initialJoints?: Record<string, number>;
  options?: SolveOptions;
};

export type SolveInput = {
  time: number;
  goals?: Record<string, Goal>;
  weights?: Record<string, number>;
};

export type Transform = { translation: Vec3; rotation: Quat };

export type SolverState = {
  time: number;
  /** Actuated joints, in `RobotInfo.jointNames` order. */
  jointValues: number[];
  joints: { name: string; value: number }[];
  origin: Transform;
  frames: { link: string; world: Transform; local: Transform }[];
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
