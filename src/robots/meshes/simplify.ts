// Set-up time: fewer triangles for the presets' visual meshes, where the eye cannot tell. The
// viewer draws every triangle on every frame, and with software WebGL (no GPU: headless browsers,
// machines without a graphics driver) the Panda's 134 000 took ~100 ms a frame. The CAD exports give
// every triangle its own three vertices (flat normals), which leaves a simplifier nothing to merge,
// so a part is welded by position, simplified by meshoptimizer within `MAX_ERROR` of its size,
// and given creased normals: smooth across faces less than `CREASE_DEGREES` apart, sharp where
// they meet at a larger angle (an edge of the casing).
import { MeshoptSimplifier } from 'meshoptimizer';
import type { MeshPart } from './meshParts';

/** The geometric error allowed, relative to the part's extent: 0.3 % (a 20 cm link moves by 0.6 mm at most). */
export const MAX_ERROR = 3e-3;
export const CREASE_DEGREES = 35;
/** Parts smaller than this are left as they are. */
const MIN_TRIANGLES = 64;

/** Vertices merged by exact position: the unique positions and the triangles' indices into them. */
export function weldPositions(positions: Float32Array, indices: Uint32Array): { positions: Float32Array; indices: Uint32Array } {
  const seen = new Map<string, number>();
  const remap = new Uint32Array(positions.length / 3);
  const kept: number[] = [];
  for (let v = 0; v < remap.length; v++) {
    const key = `${positions[3 * v]},${positions[3 * v + 1]},${positions[3 * v + 2]}`;
    let to = seen.get(key);
    if (to === undefined) {
      seen.set(key, (to = kept.length / 3));
      kept.push(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    }
    remap[v] = to;
  }
  return { positions: Float32Array.from(kept), indices: indices.map((i) => remap[i]) };
}

/**
 * One vertex per distinct (position, normal) of the triangles: a corner's normal is the area-weighted
 * mean of the faces at its position that lie within `creaseDegrees` of its own face.
 */
export function creasedVertices(positions: Float32Array, indices: Uint32Array, creaseDegrees: number) {
  const faces = indices.length / 3;
  const faceNormal = new Float32Array(indices.length); // area-weighted (cross product)
  const byVertex: number[][] = Array.from({ length: positions.length / 3 }, () => []);
  for (let f = 0; f < faces; f++) {
    const [a, b, c] = [indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]];
    const e1 = [0, 1, 2].map((k) => positions[3 * b + k] - positions[3 * a + k]);
    const e2 = [0, 1, 2].map((k) => positions[3 * c + k] - positions[3 * a + k]);
    faceNormal[3 * f] = e1[1] * e2[2] - e1[2] * e2[1];
    faceNormal[3 * f + 1] = e1[2] * e2[0] - e1[0] * e2[2];
    faceNormal[3 * f + 2] = e1[0] * e2[1] - e1[1] * e2[0];
    for (const v of [a, b, c]) byVertex[v].push(f);
  }
  const unit = (f: number) => {
    const [x, y, z] = [faceNormal[3 * f], faceNormal[3 * f + 1], faceNormal[3 * f + 2]];
    const n = Math.hypot(x, y, z) || 1;
    return [x / n, y / n, z / n];
  };
  const cos = Math.cos((creaseDegrees * Math.PI) / 180);
  const outPositions: number[] = [];
  const outNormals: number[] = [];
  const outIndices = new Uint32Array(indices.length);
  const seen = new Map<string, number>();
  for (let corner = 0; corner < indices.length; corner++) {
    const v = indices[corner];
    const own = unit(Math.floor(corner / 3));
    const sum = [0, 0, 0];
    for (const f of byVertex[v]) {
      const u = unit(f);
      if (u[0] * own[0] + u[1] * own[1] + u[2] * own[2] < cos) continue;
      for (let k = 0; k < 3; k++) sum[k] += faceNormal[3 * f + k];
    }
    const len = Math.hypot(...sum) || 1;
    const normal = sum.map((s) => s / len);
    const key = `${v}:${normal.map((x) => x.toFixed(4)).join(',')}`;
    let to = seen.get(key);
    if (to === undefined) {
      seen.set(key, (to = outPositions.length / 3));
      outPositions.push(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
      outNormals.push(...normal);
    }
    outIndices[corner] = to;
  }
  return { positions: Float32Array.from(outPositions), normals: Float32Array.from(outNormals), indices: outIndices };
}

/**
 * A triangle part simplified, with creased normals. Lines, small parts and parts with vertex colours
 * or texture coordinates (which a weld by position would mix up) are returned as they are.
 */
export async function simplifyPart(part: MeshPart): Promise<MeshPart> {
  if (part.mode !== 'triangles' || part.colors || part.uvs || part.indices.length < 3 * MIN_TRIANGLES) return part;
  await MeshoptSimplifier.ready;
  const welded = weldPositions(part.positions, part.indices);
  const [simplified] = MeshoptSimplifier.simplify(welded.indices, welded.positions, 3, 0, MAX_ERROR);
  if (simplified.length === 0) return part;
  return { ...part, ...creasedVertices(welded.positions, simplified, CREASE_DEGREES) };
}
