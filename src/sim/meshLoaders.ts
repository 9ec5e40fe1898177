// Loads link meshes for urdf-loader: DAE, STL, OBJ and GLB/GLTF. A mesh that fails is replaced by a
// visible placeholder and reported by file name, never silently dropped.
import * as THREE from 'three';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MTLLoader } from 'three/examples/jsm/loaders/MTLLoader.js';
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

/** A wireframe box standing in for a mesh that failed to load. */
export function placeholderMesh(): THREE.Object3D {
  const mesh = new THREE.Mesh(
    new THREE.BoxGeometry(0.05, 0.05, 0.05),
    new THREE.MeshBasicMaterial({ color: 0xff4d6d, wireframe: true }),
  );
  mesh.name = 'mesh-placeholder';
  return mesh;
}

/** An OBJ file with its `mtllib` materials when they load (else the URDF's material, with a warning). */
function loadObj(url: string, manager: THREE.LoadingManager, material: THREE.Material | null, done: Done, fail: (why: unknown) => void) {
  new THREE.FileLoader(manager).load(
    url,
    (data) => {
      const text = String(data);
      const finish = (materials?: MTLLoader.MaterialCreator) => {
        const loader = new OBJLoader();
        if (materials) loader.setMaterials(materials);
        const obj = loader.parse(text);
        if (!materials && material) obj.traverse((o) => ((o as THREE.Mesh).isMesh ? ((o as THREE.Mesh).material = material) : null));
        done(obj);
      };
      const lib = /^mtllib\s+(.+)$/m.exec(text)?.[1].trim();
      if (!lib) return finish();
      const dir = url.slice(0, url.lastIndexOf('/') + 1);
      new MTLLoader(manager).setResourcePath(dir).load(
        dir + lib,
        (m) => {
          m.preload();
          finish(m);
        },
        undefined,
        () => {
          console.warn(`mesh material not found: ${dir + lib} (used by ${url}); drawn with the URDF's colour`);
          finish();
        },
      );
    },
    undefined,
    fail,
  );
}

/** Loads one mesh file into an Object3D, choosing the loader by extension (of `url`, or `extension`). */
export function loadMesh(url: string, manager: THREE.LoadingManager, material: THREE.Material | null, done: Done, extension?: string) {
  const fail = (why: unknown) => done(placeholderMesh(), why instanceof Error ? why : new Error(String(why)));
  // The extension comes from the URDF's file name when the URL cannot show it (object URLs).
  const ext = extension ?? url.split('?')[0].split('.').pop()?.toLowerCase();
  if (url.startsWith('missing:')) return fail(new Error('not among the loaded files'));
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
          treatColladaColoursAsLinear(dae.scene);
          done(dae.scene);
        },
        undefined,
        fail,
      );
      return;
    case 'obj':
      loadObj(url, manager, material, done, fail);
      return;
    case 'glb':
    case 'gltf':
      new GLTFLoader(manager).load(url, (gltf) => { cleanLoadedScene(gltf.scene); done(gltf.scene); }, undefined, fail);
      return;
    default:
      fail(new Error(url.startsWith('missing:') ? `no such file among the loaded files` : `no loader for .${ext ?? '?'} files`));
  }
}
