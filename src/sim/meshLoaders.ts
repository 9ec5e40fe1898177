// Loads link meshes for urdf-loader: DAE, STL, OBJ and GLB/GLTF (also meshopt-compressed). A mesh that fails is replaced by a
// visible placeholder and reported by file name, never silently dropped.
import * as THREE from 'three';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MTLLoader } from 'three/examples/jsm/loaders/MTLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';
import { restoreDescribedMaterials } from '../robots/meshes/meshParts';
import { cleanLoadedScene, treatColladaColoursAsLinear } from '../robots/meshes/sceneFixes';

type Done = (mesh: THREE.Object3D, err?: Error) => void;

/** A wireframe box standing in for a mesh that failed to load. */
export function placeholderMesh(): THREE.Object3D {
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(0.05, 0.05, 0.05), new THREE.MeshBasicMaterial({ color: 0xff4d6d, wireframe: true }));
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
      // Meshopt-compressed files (the presets' meshes converted at set-up time) carry their three.js
      // materials in extras; other files draw with their own glTF materials.
      new GLTFLoader(manager).setMeshoptDecoder(MeshoptDecoder).load(
        url,
        (gltf) => {
          cleanLoadedScene(gltf.scene);
          restoreDescribedMaterials(gltf.scene, material);
          done(gltf.scene);
        },
        undefined,
        fail,
      );
      return;
    default:
      fail(new Error(url.startsWith('missing:') ? `no such file among the loaded files` : `no loader for .${ext ?? '?'} files`));
  }
}
