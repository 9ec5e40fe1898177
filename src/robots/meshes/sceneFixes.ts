// Fixes of known exporter quirks in loaded mesh scenes, shared by the viewer's loaders and the
// set-up time mesh conversion (so a converted file carries them already).
import * as THREE from 'three';

/** Fixes known exporter quirks in loaded scenes: zero opacity, embedded cameras and lights. */
export function cleanLoadedScene(scene: THREE.Object3D) {
  const strays: THREE.Object3D[] = [];
  scene.traverse((o) => {
    if ((o as THREE.Camera).isCamera || (o as THREE.Light).isLight) strays.push(o);
    const mesh = o as THREE.Mesh;
    if (!mesh.isMesh) return;
    const materials = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
    for (const m of materials) {
      // Some DAE files declare <transparency>0</transparency>, which three reads as invisible.
      if (m.transparent && m.opacity === 0) {
        m.opacity = 1;
        m.transparent = false;
      }
    }
  });
  for (const o of strays) o.removeFromParent();
}

/**
 * COLLADA colours are linear values, but three's ColladaLoader reads them as sRGB, which darkens
 * greys (the UR arms render nearly black). Undo that conversion on every material of `scene`.
 */
export function treatColladaColoursAsLinear(scene: THREE.Object3D) {
  const done = new Set<THREE.Material>();
  scene.traverse((o) => {
    const mesh = o as THREE.Mesh;
    if (!mesh.isMesh) return;
    for (const m of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) {
      if (done.has(m)) continue;
      done.add(m);
      const colours = m as unknown as { color?: THREE.Color; specular?: THREE.Color; emissive?: THREE.Color };
      for (const c of [colours.color, colours.specular, colours.emissive]) if (c) THREE.ColorManagement.workingToColorSpace(c, THREE.SRGBColorSpace);
    }
  });
}
