// For end-to-end tests and debugging: `window.__brio.project([x, y, z])` gives where a world point
// appears on the page (CSS pixels), so a test can grab a gizmo the way a person would.
import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import * as THREE from 'three';
import type { Vec3 } from '../solver/types';

declare global {
  interface Window {
    __brioProject?: (p: Vec3) => { x: number; y: number };
  }
}

export function ExposeProjection() {
  const camera = useThree((s) => s.camera);
  const gl = useThree((s) => s.gl);
  useEffect(() => {
    window.__brioProject = (p) => {
      const v = new THREE.Vector3(...p).project(camera);
      const r = gl.domElement.getBoundingClientRect();
      return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
    };
    return () => void delete window.__brioProject;
  }, [camera, gl]);
  return null;
}
