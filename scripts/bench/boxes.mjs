// Random world boxes near the benchmark path that leave the target reachable: every box is at least
// CLEARANCE from the robot's whole collision model (not just the end effector's point) in every
// pose the robot takes tracking the path with no boxes at all, and in its zero and ready poses.
// So the unobstructed motion stays valid and Collision Avoidance (margin 5 cm) does not have to
// give up any tracking; any error it adds is the solver's own doing.

/** Clearance (m) from the robot at every pose of the unobstructed path: the default collision margin. */
export const CLEARANCE = 0.05;
const CANDIDATES_PER_BATCH = 400;
const MAX_CANDIDATES = 8000;

/** SplitMix-like deterministic generator (32-bit math is enough here). */
export function rng(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x9e3779b9) >>> 0;
    let z = s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
    return ((z ^ (z >>> 16)) >>> 0) / 4294967296;
  };
}

/** The joint values the robot takes when `config` (no boxes) tracks `frames`, every `stride`-th frame. */
function unobstructedPoses(wasm, config, frames, linkShapes, stride = 3) {
  const solver = new wasm.Solver({ ...config, shapes: linkShapes });
  const names = solver.jointNames();
  const poses = [{}, config.initialJoints];
  frames.forEach((f, i) => {
    const state = solver.solve({ time: f.time, goals: { position: { type: 'Translation', value: f.target } } });
    if (i % stride === 0) poses.push(Object.fromEntries(names.map((n, k) => [n, state.jointValues[k]])));
  });
  solver.free?.();
  return poses;
}

/** Names of the candidate boxes that come within CLEARANCE of the robot in some pose. */
function blocked(wasm, urdf, poses, candidates, linkShapes) {
  const out = new Set();
  const options = { collision: { reportDistance: CLEARANCE } };
  for (const joints of poses) {
    const s = new wasm.Solver({ urdf, objectives: [], initialJoints: joints, shapes: [...linkShapes, ...candidates], options });
    for (const p of s.solve({ time: 0, proximity: true }).proximity) if (p.distance <= CLEARANCE) out.add(p.shape2);
    s.free?.();
  }
  return out;
}

/**
 * `count` boxes (3–8 cm edges) placed at random in a region around the path (0.5 × 0.7 × 0.6 m
 * centred on the circle), each clear of the unobstructed motion as described above; `linkShapes`:
 * the robot's shapes beyond its URDF primitives (the studio's hulls), part of its collision model.
 */
export function boxesNearPath(wasm, config, frames, center, count, linkShapes = []) {
  const rand = rng(1234 + count);
  const poses = unobstructedPoses(wasm, config, frames, linkShapes);
  const boxes = [];
  for (let made = 0; boxes.length < count && made < MAX_CANDIDATES;) {
    const candidates = [];
    for (let k = 0; k < CANDIDATES_PER_BATCH; k++, made++) {
      const size = [0.03 + 0.05 * rand(), 0.03 + 0.05 * rand(), 0.03 + 0.05 * rand()];
      const p = [center[0] - 0.15 + 0.5 * rand(), center[1] - 0.35 + 0.7 * rand(), center[2] - 0.3 + 0.6 * rand()];
      candidates.push({ name: `candidate${made}`, frame: 'world', pose: { translation: p, rotation: [0, 0, 0, 1] }, type: 'Box', size });
    }
    const out = blocked(wasm, config.urdf, poses, candidates, linkShapes);
    for (const c of candidates) {
      if (boxes.length < count && !out.has(c.name)) boxes.push({ ...c, name: `box${boxes.length}` });
    }
  }
  if (boxes.length < count) throw new Error(`could only place ${boxes.length} of ${count} boxes`);
  return boxes;
}
