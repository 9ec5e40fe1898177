import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import type { MeshPart } from './meshParts';
import { CREASE_DEGREES, MAX_ERROR, creasedVertices, simplifyPart, weldPositions } from './simplify';

/** A geometry as the CAD exports give it: every triangle with its own three vertices (flat normals). */
function flatPart(geometry: THREE.BufferGeometry, name = 'part'): MeshPart {
  const flat = geometry.toNonIndexed();
  flat.computeVertexNormals();
  const positions = flat.getAttribute('position').array as Float32Array;
  return {
    name,
    mode: 'triangles',
    positions: Float32Array.from(positions),
    normals: Float32Array.from(flat.getAttribute('normal').array as Float32Array),
    colors: null,
    uvs: null,
    indices: Uint32Array.from({ length: positions.length / 3 }, (_, i) => i),
    material: { urdf: true },
  } as MeshPart;
}

const triangles = (p: MeshPart) => p.indices.length / 3;

/** The largest distance from a point of `from` to the nearest vertex of `to` (a one-sided Hausdorff bound on vertices). */
function farthest(from: Float32Array, to: Float32Array): number {
  let worst = 0;
  for (let i = 0; i < from.length; i += 3) {
    let best = Infinity;
    for (let j = 0; j < to.length; j += 3) best = Math.min(best, Math.hypot(from[i] - to[j], from[i + 1] - to[j + 1], from[i + 2] - to[j + 2]));
    worst = Math.max(worst, best);
  }
  return worst;
}

describe('weldPositions', () => {
  it('merges the corners a flat export repeats, keeping the triangles', () => {
    const part = flatPart(new THREE.BoxGeometry(1, 1, 1));
    expect(part.positions.length / 3).toBe(36);
    const welded = weldPositions(part.positions, part.indices);
    expect(welded.positions.length / 3).toBe(8);
    expect(welded.indices.length).toBe(36);
  });
});

describe('creasedVertices', () => {
  it('keeps a box sharp: each corner gets one normal per face it touches', () => {
    const part = flatPart(new THREE.BoxGeometry(1, 1, 1));
    const welded = weldPositions(part.positions, part.indices);
    const out = creasedVertices(welded.positions, welded.indices, CREASE_DEGREES);
    expect(out.positions.length / 3).toBe(24);
    for (let i = 0; i < out.normals.length; i += 3) {
      const axis = [0, 1, 2].filter((k) => Math.abs(out.normals[i + k]) > 0.999);
      expect(axis).toHaveLength(1); // a face normal, not a blend across the edge
    }
  });

  it('makes a sphere smooth: one vertex per position, its normal pointing outwards', () => {
    const part = flatPart(new THREE.SphereGeometry(1, 32, 16));
    const welded = weldPositions(part.positions, part.indices);
    const out = creasedVertices(welded.positions, welded.indices, CREASE_DEGREES);
    for (let i = 0; i < out.positions.length; i += 3) {
      const p = new THREE.Vector3(out.positions[i], out.positions[i + 1], out.positions[i + 2]).normalize();
      const n = new THREE.Vector3(out.normals[i], out.normals[i + 1], out.normals[i + 2]);
      expect(p.dot(n)).toBeGreaterThan(0.99);
    }
    expect(out.positions.length / 3).toBeLessThan(part.positions.length / 3 / 4);
  });
});

describe('simplifyPart', () => {
  it('draws a finely tessellated part with far fewer triangles, within the error of its size', async () => {
    const part = flatPart(new THREE.CylinderGeometry(0.05, 0.05, 0.2, 64, 40));
    const simplified = await simplifyPart(part);
    expect(triangles(simplified)).toBeLessThan(triangles(part) / 4);
    // every vertex kept lies on the original, and the original's vertices are near the kept surface
    const extent = Math.hypot(0.1, 0.1, 0.2);
    expect(farthest(simplified.positions, part.positions)).toBeLessThan(1e-9);
    const r = (p: Float32Array) => Math.max(...Array.from({ length: p.length / 3 }, (_, i) => Math.hypot(p[3 * i], p[3 * i + 2])));
    expect(Math.abs(r(simplified.positions) - 0.05)).toBeLessThan(MAX_ERROR * extent);
    expect(simplified.normals!.length).toBe(simplified.positions.length);
    expect(Math.max(...simplified.indices)).toBe(simplified.positions.length / 3 - 1);
  });

  it('leaves lines, small parts and parts with colours or texture coordinates as they are', async () => {
    const small = flatPart(new THREE.BoxGeometry(1, 1, 1));
    expect(await simplifyPart(small)).toBe(small);
    const big = flatPart(new THREE.SphereGeometry(1, 32, 16));
    const coloured = { ...big, colors: new Float32Array(big.positions.length) };
    expect(await simplifyPart(coloured)).toBe(coloured);
    const lines = { ...big, mode: 'lines' as const };
    expect(await simplifyPart(lines)).toBe(lines);
  });
});
