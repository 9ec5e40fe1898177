// Two independent forward kinematics must agree: our Rust solver (real wasm) and urdf-loader's
// three.js model, for every preset and 50 random joint vectors, within 1e-6 m and 1e-6 rad.
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';
import { beforeAll, describe, expect, it } from 'vitest';
import { ROBOT_PRESETS } from '../src/robots/catalog';
import { installNodeDomParser } from '../src/robots/nodeDom';
import type { RobotInfo, SolverState, WasmApi } from '../src/solver/types';
import { loadWasm, readRobotFile } from './helpers/wasm';

let api: WasmApi;
beforeAll(async () => {
  installNodeDomParser();
  api = await loadWasm();
});

function rng(seed: number) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomJoints(info: RobotInfo, random: () => number): Record<string, number> {
  const out: Record<string, number> = {};
  for (const j of info.joints) {
    if (!j.actuated) continue;
    // Unbounded (continuous) joints: types.ts says null, the wasm build currently sends ±Infinity.
    const lo = Number.isFinite(j.lower) ? j.lower! : -Math.PI;
    const hi = Number.isFinite(j.upper) ? j.upper! : Math.PI;
    out[j.name] = lo + (hi - lo) * random();
  }
  return out;
}

/** Rotation angle between two unit quaternions [x, y, z, w], robust near zero. */
function angleBetween(a: number[], b: THREE.Quaternion): number {
  const q = new THREE.Quaternion(a[0], a[1], a[2], a[3]).invert().multiply(b);
  return 2 * Math.atan2(Math.hypot(q.x, q.y, q.z), Math.abs(q.w));
}

describe.each(ROBOT_PRESETS.map((p) => [p.id, p] as const))('forward kinematics of %s', (_id, preset) => {
  it('solver and urdf-loader agree on every link for 50 random joint vectors', () => {
    const urdf = readRobotFile(`${preset.id}/${preset.urdf}`);
    const info = api.inspectUrdf(urdf);
    const loader = new URDFLoader();
    loader.loadMeshCb = (_url, _manager, _material, done) => done(new THREE.Object3D());
    const robot = loader.parse(urdf);
    const random = rng(preset.id.length * 7919 + 17);
    let worstPos = 0;
    let worstRot = 0;
    let compared = 0;
    for (let sample = 0; sample < 50; sample++) {
      const joints = randomJoints(info, random);
      const solver = new api.Solver({ urdf, objectives: [], initialJoints: joints });
      const state: SolverState = solver.solve({ time: 0 });
      solver.free();
      // Only the actuated joints are driven; mimic joints follow their master in both models.
      info.jointNames.forEach((name, i) => {
        expect(state.jointValues[i], `${name} stays where it was put`).toBeCloseTo(joints[name], 9);
        robot.setJointValue(name, state.jointValues[i]);
      });
      robot.updateMatrixWorld(true);
      const base = robot.matrixWorld.clone().invert();
      for (const f of state.frames) {
        const link = robot.links[f.link];
        expect(link, `urdf-loader has link ${f.link}`).toBeDefined();
        const m = base.clone().multiply(link.matrixWorld);
        const p = new THREE.Vector3();
        const q = new THREE.Quaternion();
        m.decompose(p, q, new THREE.Vector3());
        const t = f.world.translation;
        worstPos = Math.max(worstPos, Math.hypot(p.x - t[0], p.y - t[1], p.z - t[2]));
        worstRot = Math.max(worstRot, angleBetween(f.world.rotation, q));
        compared++;
      }
    }
    expect(compared).toBe(50 * info.links.length);
    expect(worstPos).toBeLessThan(1e-6);
    expect(worstRot).toBeLessThan(1e-6);
  });
});
