// The core solver guarantees checked through the built wasm package in Node: every error kind
// reaches JS as an Error named by its kind, determinism with a seed, run-time shapes = construction
// shapes, and the full state shape.
import { describe, expect, it } from 'vitest';
import type { ObjectiveSpec, ShapeSpec, SolverConfig, SolverState } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

const panda = () => readRobotFile('panda/urdf/panda_collision.urdf');
const ready = { panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, panda_joint7: 0.785 };
const objectives: ObjectiveSpec[] = [
  { name: 'reach', kind: 'PositionMatch', link: 'panda_hand', weight: 50 },
  { name: 'smooth', kind: 'SmoothnessMacro', weight: 10 },
  { name: 'avoid', kind: 'CollisionAvoidance', weight: 20 },
  { name: 'wander', kind: 'JointLiveliness', joint: 'panda_joint1', frequency: 1, weight: 5, goal: { type: 'Scalar', value: 0.2 } },
];
const box: ShapeSpec = { name: 'box', frame: 'world', type: 'Box', size: [0.1, 0.1, 0.1], pose: { translation: [0.45, 0, 0.3], rotation: [0, 0, 0, 1] } };
const config = (extra: Partial<SolverConfig> = {}): SolverConfig => ({ urdf: panda(), objectives, initialJoints: ready, ...extra });

function errorName(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(Error);
    return (e as Error).name;
  }
  throw new Error('expected an error');
}

function run(solver: { solve(i: unknown): SolverState }, frames: number, firstUpdates: unknown[] = []): number[][] {
  return Array.from(
    { length: frames },
    (_, i) =>
      solver.solve({
        time: i / 60,
        goals: { reach: { type: 'Translation', value: [0.45, 0.2 * Math.sin(i / 30), 0.5] } },
        shapeUpdates: i === 0 ? firstUpdates : [],
      }).jointValues,
  );
}

describe('the solver through wasm', () => {
  it('throws every error kind as a named Error, and a failed solve loses nothing', async () => {
    const { Solver } = await loadWasm();
    expect(errorName(() => new Solver({ urdf: 'nope', objectives: [] }))).toBe('invalidUrdf');
    expect(errorName(() => new Solver({ urdf: '<robot name="e"></robot>', objectives: [] }))).toBe('emptyRobot');
    expect(errorName(() => new Solver(config({ objectives: [{ name: 'x', kind: 'PositionMatch', link: 'hnd' }] })))).toBe('unknownLink');
    expect(errorName(() => new Solver(config({ objectives: [{ name: 'x', kind: 'JointMatch', joint: 'j9' }] })))).toBe('unknownJoint');
    expect(errorName(() => new Solver(config({ objectives: [objectives[0], objectives[0]] })))).toBe('duplicateObjective');
    expect(errorName(() => new Solver(config({ shapes: [{ ...box, frame: 'panda_hnd' }] })))).toBe('unknownLink');
    expect(errorName(() => new Solver(config({ shapes: [{ ...box, size: [0.1, -1, 0.1] }] })))).toBe('invalidNumber');
    expect(errorName(() => new Solver(config({ shapes: [box, box] })))).toBe('invalidInput');
    const solver = new Solver(config({ shapes: [box] }));
    const good = solver.solve({ time: 0, goals: { reach: { type: 'Translation', value: [0.4, 0, 0.5] } } });
    expect(errorName(() => solver.solve({ time: 0.1, goals: { reach: { type: 'Scalar', value: 1 } } }))).toBe('wrongGoalType');
    expect(errorName(() => solver.solve({ time: 0.1, goals: { rech: { type: 'Translation', value: [0, 0, 0] } } }))).toBe('unknownObjective');
    expect(errorName(() => solver.solve({ time: Number.NaN }))).toBe('invalidNumber');
    expect(errorName(() => solver.solve({ time: 0.1, weights: { reach: Number.POSITIVE_INFINITY } }))).toBe('invalidNumber');
    expect(errorName(() => solver.solve({ time: 0.1, shapeUpdates: [{ op: 'delete', name: 'bx' }] }))).toBe('invalidInput');
    const next = solver.solve({ time: 1 / 60 });
    const hand = (s: SolverState) => s.frames.find((f) => f.link === 'panda_hand')!.world.translation;
    expect(Math.hypot(...hand(next).map((v, i) => v - hand(good)[i]))).toBeLessThan(0.05);
    // The shape survived the failed delete: it can still be moved.
    solver.solve({ time: 2 / 60, shapeUpdates: [{ op: 'move', name: 'box', pose: { translation: [0.5, 0, 0.3], rotation: [0, 0, 0, 1] } }] });
  });

  it('is deterministic with a seed and a run-time shape equals the same shape at construction', async () => {
    const { Solver } = await loadWasm();
    const a = run(new Solver(config({ shapes: [box], options: { seed: 3 } })), 90);
    const b = run(new Solver(config({ shapes: [box], options: { seed: 3 } })), 90);
    const c = run(new Solver(config({ shapes: [], options: { seed: 3 } })), 90, [{ op: 'add', shape: box }]);
    const d = run(new Solver(config({ shapes: [box], options: { seed: 4 } })), 90);
    expect(b).toEqual(a);
    expect(c).toEqual(a);
    expect(d).not.toEqual(a);
  });

  it('describes missing limits as null, never as ±Infinity (inspectUrdf and robotInfo)', async () => {
    const { Solver, inspectUrdf } = await loadWasm();
    const urdf = `<robot name="spin">
      <link name="base"/><link name="wheel"/><link name="arm"/>
      <joint name="spin" type="continuous"><parent link="base"/><child link="wheel"/><axis xyz="0 0 1"/></joint>
      <joint name="lift" type="revolute"><parent link="wheel"/><child link="arm"/><axis xyz="0 1 0"/>
        <limit lower="-1" upper="1.5" velocity="0" effort="1"/></joint>
    </robot>`;
    for (const info of [inspectUrdf(urdf), new Solver({ urdf, objectives: [] }).robotInfo()]) {
      const spin = info.joints.find((j) => j.name === 'spin')!;
      const lift = info.joints.find((j) => j.name === 'lift')!;
      expect([spin.lower, spin.upper, spin.maxVelocity]).toEqual([null, null, null]);
      expect([lift.lower, lift.upper, lift.maxVelocity]).toEqual([-1, 1.5, null]);
      expect(JSON.stringify(info)).not.toMatch(/Infinity/);
    }
  });

  it('prints huge and tiny numbers compactly in error messages', async () => {
    const { Solver } = await loadWasm();
    const message = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        return (e as Error).message;
      }
      throw new Error('expected an error');
    };
    const solver = new Solver(config());
    solver.solve({ time: 1 });
    expect(message(() => solver.solve({ time: 1, weights: { reach: -1e300 } }))).toBe("invalid number for weight of 'reach': -1e+300 is negative");
    expect(message(() => solver.solve({ time: 2.5e-9 }))).toBe("invalid number for time: 2.5e-9 is before the previous frame's time 1");
  });

  it('returns frames, joints with mimics, origin, centre of mass, costs and a report', async () => {
    const { Solver } = await loadWasm();
    const s: SolverState = new Solver(config()).solve({ time: 0 });
    expect(s.frames.map((f) => f.link)).toContain('panda_hand');
    expect(s.joints.map((j) => j.name)).toContain('panda_finger_joint2');
    expect(s.origin.rotation).toEqual([0, 0, 0, 1]);
    expect(s.centerOfMass[2]).toBeGreaterThan(0.1);
    expect(s.costs.map((c) => c.name)).toEqual(objectives.map((o) => o.name));
    expect(typeof s.converged).toBe('boolean');
    // The state is assembled on the JS side from one number buffer: same fields, in the Rust order.
    expect(Object.keys(s)).toEqual([
      'time',
      'jointValues',
      'joints',
      'origin',
      'frames',
      'proximity',
      'centerOfMass',
      'costs',
      'totalCost',
      'iterations',
      'converged',
    ]);
    expect(Object.keys(s.frames[0])).toEqual(['link', 'world', 'local']);
    expect(s.jointValues).toHaveLength(new Solver(config()).robotInfo().jointNames.length);
    expect(Number.isInteger(s.iterations)).toBe(true);
    const wide = { collision: { reportDistance: 0.5 } };
    const near = new Solver(config({ shapes: [box], options: wide })).solve({ time: 0, proximity: true }).proximity.find((p) => p.shape2 === 'box');
    expect(near).toBeDefined();
    expect(Object.keys(near!)).toEqual(['shape1', 'shape2', 'distance', 'points']);
    expect(near!.points.flat().every(Number.isFinite)).toBe(true);
  });
});
