// Loads link meshes for urdf-loader: DAE, STL, OBJ and GLB/GLTF. A mesh that fails is replaced by a
// visible placeholder and reported by file name, never silently dropped.
import * as THREE from 'three';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';

type Done = (mesh: THREE.Object3D, err?: Error) => void;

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

/** A wireframe box standing in for a mesh that failed to load. */
export function placeholderMesh(): THREE.Object3D {
  const mesh = new THREE.Mesh(
    new THREE.BoxGeometry(0.05, 0.05, 0.05),
    new THREE.MeshBasicMaterial({ color: 0xff4d6d, wireframe: true }),
  );
  mesh.name = 'mesh-placeholder';
  return mesh;
}

/** Loads one mesh file into an Object3D, choosing the loader by extension. */
export function loadMesh(url: string, manager: THREE.LoadingManager, material: THREE.Material | null, done: Done) {
  const fail = (why: unknown) => done(placeholderMesh(), why instanceof Error ? why : new Error(String(why)));
  const ext = url.split('?')[0].split('.').pop()?.toLowerCase();
  switch (ext) {
    case 'stl':
      new STLLoader(manager).load(url, (g) => done(new THREE.Mesh(g, material ?? new THREE.MeshStandardMaterial({ color: 0xb8bec8 }))), undefined, fail);
      return;
    case 'dae':
      new ColladaLoader(manager).load(
        url,
        (dae) => {
          if (!dae) return fail(new Error('not a COLLADA file'));
          cleanLoadedScene(dae.scene);
          done(dae.scene);
        },
        undefined,
        fail,
      );
      return;
    case 'obj':
      new OBJLoader(manager).load(
        url,
        (obj) => {
          if (material) obj.traverse((o) => ((o as THREE.Mesh).isMesh ? ((o as THREE.Mesh).material = material) : null));
          done(obj);
        },
        undefined,
        fail,
      );
      return;
    case 'glb':
    case 'gltf':
      new GLTFLoader(manager).load(url, (gltf) => { cleanLoadedScene(gltf.scene); done(gltf.scene); }, undefined, fail);
      return;
    default:
      fail(new Error(`no loader for .${ext ?? '?'} files`));
  }
}
