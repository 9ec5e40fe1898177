// The convex hull of a point cloud (three's quickhull), reduced to its vertices.
import * as THREE from 'three';
import { ConvexHull } from 'three/examples/jsm/math/ConvexHull.js';
import type { Vec3 } from '../../solver/types';

const round = (v: number) => Math.round(v * 1e6) / 1e6; // micrometres: plenty for collision

/**
 * Hull vertices of `points` (x,y,z triples), each scaled by `scale`, rounded to 1 µm and deduplicated.
 * Throws when the points span no volume (fewer than 4 points or all coplanar).
 */
export function convexHullVertices(points: Float32Array | number[], scale: Vec3 = [1, 1, 1]): Vec3[] {
  const vs: THREE.Vector3[] = [];
  for (let i = 0; i + 2 < points.length; i += 3) vs.push(new THREE.Vector3(points[i] * scale[0], points[i + 1] * scale[1], points[i + 2] * scale[2]));
  if (vs.length < 4) throw new Error(`a convex hull needs at least 4 points, got ${vs.length}`);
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
