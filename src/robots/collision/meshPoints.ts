// A mesh file's vertex positions, placed exactly as the viewer places the mesh inside its link
// (urdf-loader resets the loaded root's position and rotation but keeps its unit scale). Uses three's
// own parsers, so it runs in the browser and in Node (with a DOMParser for COLLADA).
import * as THREE from 'three';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { MTLLoader } from 'three/examples/jsm/loaders/MTLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';

export function meshExtension(path: string): string {
  return path.split('?')[0].split('.').pop()?.toLowerCase() ?? '';
}

/** Places a loaded mesh root as urdf-loader does: position and rotation reset, unit scale kept. */
export function placeAsUrdfLoader(root: THREE.Object3D) {
  root.position.set(0, 0, 0);
  root.quaternion.identity();
  root.updateMatrixWorld(true);
}

function positionsOf(root: THREE.Object3D): Float32Array {
  placeAsUrdfLoader(root);
  const out: number[] = [];
  const v = new THREE.Vector3();
  root.traverse((o) => {
    const mesh = o as THREE.Mesh;
    if (!mesh.isMesh || !mesh.geometry?.attributes.position) return;
    const pos = mesh.geometry.attributes.position;
    for (let i = 0; i < pos.count; i++) {
      v.fromBufferAttribute(pos, i).applyMatrix4(mesh.matrixWorld);
      out.push(v.x, v.y, v.z);
    }
  });
  return new Float32Array(out);
}

/** Runs `fn` without three's informational loader chatter (version and up-axis notes). */
function quietly<T>(fn: () => T): T {
  const { warn, log, debug } = console;
  const filter =
    (out: typeof console.warn) =>
    (...args: unknown[]) => {
      if (typeof args[0] === 'string' && args[0].startsWith('THREE.ColladaLoader: ') && !/error|fail/i.test(args[0])) return;
      out(...args);
    };
  console.warn = filter(warn);
  console.log = filter(log);
  console.debug = filter(debug);
  try {
    return fn();
  } finally {
    console.warn = warn;
    console.log = log;
    console.debug = debug;
  }
}

/** Parses one mesh file (DAE, STL, OBJ, GLB/GLTF) with three's own loaders. Throws for other formats. */
export async function parseMeshFile(bytes: ArrayBuffer, path: string, objMaterials?: MTLLoader.MaterialCreator): Promise<THREE.Object3D> {
  const ext = meshExtension(path);
  const text = () => new TextDecoder().decode(bytes);
  switch (ext) {
    case 'stl':
      return new THREE.Mesh(new STLLoader().parse(bytes));
    case 'obj': {
      const loader = new OBJLoader();
      if (objMaterials) loader.setMaterials(objMaterials);
      return loader.parse(text());
    }
    case 'dae': {
      const dae = quietly(() => new ColladaLoader().parse(text(), ''));
      if (!dae) throw new Error(`${path} is not a COLLADA file`);
      return dae.scene;
    }
    case 'glb':
    case 'gltf':
      return (await new GLTFLoader().parseAsync(ext === 'glb' ? bytes : text(), '')).scene;
    default:
      throw new Error(`no reader for .${ext || '?'} mesh files (${path})`);
  }
}

/** Vertex positions of one mesh file (DAE, STL, OBJ, GLB/GLTF) as x,y,z triples. Throws for other formats. */
export async function meshPoints(bytes: ArrayBuffer, path: string): Promise<Float32Array> {
  const points = positionsOf(await parseMeshFile(bytes, path));
  if (points.length === 0) throw new Error(`${path} has no vertices`);
  return points;
}
