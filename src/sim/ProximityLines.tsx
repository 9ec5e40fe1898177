// Proximity view: a line between the closest points of each near pair of collision bodies the
// solver reports, red at contact, amber when close, green when clear.
import { useFrame } from '@react-three/fiber';
import { useMemo } from 'react';
import * as THREE from 'three';
import { liveStore } from '../store/liveStore';

const MAX_LINES = 64;
/** Pairs farther apart than this are not drawn (metres). */
export const SHOWN_WITHIN = 0.3;
const RED = new THREE.Color('#ef4444');
const AMBER = new THREE.Color('#f59e0b');
const GREEN = new THREE.Color('#22c55e');

export function proximityColor(distance: number): THREE.Color {
  if (distance < 0.02) return RED;
  if (distance < 0.08) return AMBER;
  return GREEN;
}

export function ProximityLines() {
  const lines = useMemo(() => {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(MAX_LINES * 6), 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(MAX_LINES * 6), 3));
    const segments = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false, transparent: true }));
    segments.renderOrder = 5;
    segments.frustumCulled = false;
    return segments;
  }, []);
  useFrame(() => {
    const proximity = liveStore.getState().lastState?.proximity ?? [];
    const near = proximity
      .filter((p) => p.distance < SHOWN_WITHIN)
      .sort((a, b) => a.distance - b.distance)
      .slice(0, MAX_LINES);
    const pos = lines.geometry.getAttribute('position') as THREE.BufferAttribute;
    const col = lines.geometry.getAttribute('color') as THREE.BufferAttribute;
    near.forEach((p, i) => {
      const c = proximityColor(p.distance);
      for (let e = 0; e < 2; e++) {
        pos.setXYZ(2 * i + e, ...p.points[e]);
        col.setXYZ(2 * i + e, c.r, c.g, c.b);
      }
    });
    lines.geometry.setDrawRange(0, near.length * 2);
    pos.needsUpdate = true;
    col.needsUpdate = true;
  });
  return <primitive object={lines} />;
}
