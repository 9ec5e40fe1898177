// The presets' converted meshes, parsed once per session: showing a preset again, or a mesh a
// robot uses several times (Romeo's), clones the parsed scene (sharing geometry and materials)
// instead of fetching and decoding it again. Other meshes (user files, originals) load every time.
import * as THREE from 'three';
import { setMeshPrefetcher } from '../robots/meshPrefetch';
import { loadMesh } from './meshLoaders';

type Loaded = { scene: THREE.Object3D; err?: Error };
const cache = new Map<string, Promise<Loaded>>();

const cacheable = (url: string) => url.startsWith('/robots/') && /\.glb$/i.test(url);

/** An instance of a cached scene: shared resources marked (never disposed), the URDF's material applied. */
function instance(scene: THREE.Object3D, material: THREE.Material | null): THREE.Object3D {
  const copy = scene.clone(true);
  copy.traverse((o) => {
    const mesh = o as THREE.Mesh;
    if (!mesh.isMesh && !(o as THREE.LineSegments).isLineSegments) return;
    mesh.userData.sharedResources = true;
    if (mesh.userData.urdfMaterial && material) mesh.material = material;
  });
  return copy;
}

function cached(url: string, manager: THREE.LoadingManager, extension?: string): Promise<Loaded> {
  let entry = cache.get(url);
  if (!entry) {
    entry = new Promise<Loaded>((resolve) => loadMesh(url, manager, null, (scene, err) => resolve({ scene, err }), extension));
    cache.set(url, entry);
  }
  return entry;
}

// A preset being loaded names its meshes before the viewer asks for them: start them now.
setMeshPrefetcher((urls) => urls.filter(cacheable).forEach((url) => void cached(url, new THREE.LoadingManager())));

/** `loadMesh`, through the session cache for the presets' converted meshes. */
export function loadMeshCached(
  url: string,
  manager: THREE.LoadingManager,
  material: THREE.Material | null,
  done: (mesh: THREE.Object3D, err?: Error) => void,
  extension?: string,
) {
  if (!cacheable(url)) return loadMesh(url, manager, material, done, extension);
  void cached(url, manager, extension).then(({ scene, err }) => {
    if (err) {
      cache.delete(url); // a failure is retried next time
      return done(scene, err);
    }
    done(instance(scene, material));
  });
}
