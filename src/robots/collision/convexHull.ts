// The convex hull of a point cloud (three's quickhull), reduced to its vertices.
import * as THREE from 'three';
import { ConvexHull } from 'three/examples/jsm/math/ConvexHull.js';
import type { Vec3 } from '../../solver/types';

const round = (v: number) => Math.round(v * 1e6) / 1e6; // micrometres: plenty for collision

/** How far the points reach out of the plane through three spread-out ones (0: flat or collinear). */
function thickness(vs: THREE.Vector3[]): number {
  const far = (from: (v: THREE.Vector3) => number) => vs.reduce((best, v) => (from(v) > from(best) ? v : best), vs[0]);
  const a = vs[0];
  const b = far((v) => v.distanceToSquared(a));
  const ab = b.clone().sub(a);
  const c = far((v) => v.clone().sub(a).cross(ab).lengthSq());
  const n = ab.clone().cross(c.clone().sub(a));
  if (n.lengthSq() === 0) return 0;
  n.normalize();
  return Math.abs(
    far((v) => Math.abs(v.clone().sub(a).dot(n)))
      .clone()
      .sub(a)
      .dot(n),
  );
}

/**
 * Hull vertices of `points` (x,y,z triples), each scaled by `scale`, rounded to 1 µm and deduplicated.
 * Throws when the points span no volume (fewer than 4 points or all coplanar).
 */
export function convexHullVertices(points: Float32Array | number[], scale: Vec3 = [1, 1, 1]): Vec3[] {
  const vs: THREE.Vector3[] = [];
  for (let i = 0; i + 2 < points.length; i += 3) vs.push(new THREE.Vector3(points[i] * scale[0], points[i + 1] * scale[1], points[i + 2] * scale[2]));
  if (vs.length < 4) throw new Error(`a convex hull needs at least 4 points, got ${vs.length}`);
  if (thickness(vs) < 1e-9) throw new Error('the points are flat: they span no volume');
  const hull = new ConvexHull().setFromPoints(vs);
  const seen = new Set<string>();
  const out: Vec3[] = [];
  for (const face of hull.faces) {
    let edge = face.edge;
    do {
      const p = edge.head().point;
      const v: Vec3 = [round(p.x), round(p.y), round(p.z)];
      const key = v.join(',');
      if (!seen.has(key)) {
        seen.add(key);
        out.push(v);
      }
      edge = edge.next;
    } while (edge !== face.edge);
  }
  if (out.length < 4) throw new Error('the points are flat: they span no volume');
  return out;
}
