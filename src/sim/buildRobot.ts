// Builds the three.js model of a URDF with urdf-loader and reports mesh progress and failures.
// Robots whose meshes are not installed get the fitted shapes as visuals instead.
import * as THREE from 'three';
import URDFLoader, { type URDFRobot } from 'urdf-loader';
import type { ShapeSpec } from '../solver/types';
import type { MeshReport } from '../store/robotStore';
import { meshExtension } from '../robots/collision/meshPoints';
import { loadMeshCached } from './meshCache';
import { shapeMesh } from './shapeMesh';

export type BuiltRobot = { robot: URDFRobot; dispose: () => void };

export type BuildOptions = {
  /** Draw these shapes (in their link frames) instead of loading any mesh. */
  primitiveVisuals?: ShapeSpec[];
};

const FITTED_COLOURS = [0xe8eaed, 0x9aa4b2]; // alternating light and mid grey, as the real robots

function addPrimitiveVisuals(robot: URDFRobot, shapes: ShapeSpec[]) {
  const materials = FITTED_COLOURS.map((color) => new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.05 }));
  const links = Object.keys(robot.links);
  for (const shape of shapes) {
    const link = robot.links[shape.frame];
    if (!link) continue;
    const mesh = shapeMesh(shape, materials[links.indexOf(shape.frame) % materials.length]);
    mesh.userData.fitted = true;
    link.add(mesh);
  }
}

/**
 * Parses `urdf` and starts loading its meshes. `resolveUri` maps each mesh URI to a URL;
 * `onMeshes` is called as meshes load or fail, ending with `done: true`.
 */
export function buildRobot(urdf: string, resolveUri: (uri: string) => string, onMeshes: (r: MeshReport) => void, options: BuildOptions = {}): BuiltRobot {
  const report: MeshReport = { total: 0, loaded: 0, failed: [], done: false };
  const publish = () => {
    report.done = report.loaded + report.failed.length === report.total;
    onMeshes({ ...report, failed: [...report.failed] });
  };
  const manager = new THREE.LoadingManager();
  const loader = new URDFLoader(manager);
  loader.packages = (pkg: string) => `package://${pkg}`;
  const primitives = options.primitiveVisuals;
  loader.loadMeshCb = (url, mgr, material, done) => {
    if (primitives) return done(new THREE.Object3D()); // meshes not installed: fitted shapes below
    report.total += 1;
    const resolved = resolveUri(url);
    loadMeshCached(
      resolved,
      mgr,
      material,
      (mesh, err) => {
        if (err) {
          report.failed.push(`${resolved.replace(/^missing:/, '')}: ${err.message}`);
          console.warn(`mesh failed: ${resolved}: ${err.message}`);
        } else report.loaded += 1;
        done(mesh);
        publish();
      },
      /^(blob|data):/i.test(resolved) ? meshExtension(url) : undefined,
    ); // object URLs show no extension: the URDF's says
  };
  const robot = loader.parse(urdf);
  if (primitives) addPrimitiveVisuals(robot, primitives);
  publish();
  const dispose = () => {
    robot.traverse((o) => {
      const mesh = o as THREE.Mesh;
      if (!mesh.isMesh) return;
      if (mesh.userData.sharedResources) return; // the session's mesh cache owns them
      mesh.geometry?.dispose();
      const materials = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
      materials.forEach((m) => m?.dispose());
    });
    robot.removeFromParent();
  };
  return { robot, dispose };
}
