// Builds the three.js model of a URDF with urdf-loader and reports mesh progress and failures.
import * as THREE from 'three';
import URDFLoader, { type URDFRobot } from 'urdf-loader';
import type { MeshReport } from '../store/robotStore';
import { loadMesh } from './meshLoaders';

export type BuiltRobot = { robot: URDFRobot; dispose: () => void };

/**
 * Parses `urdf` and starts loading its meshes. `resolveUri` maps each mesh URI to a URL;
 * `onMeshes` is called as meshes load or fail, ending with `done: true`.
 */
export function buildRobot(urdf: string, resolveUri: (uri: string) => string, onMeshes: (r: MeshReport) => void): BuiltRobot {
  const report: MeshReport = { total: 0, loaded: 0, failed: [], done: false };
  const publish = () => {
    report.done = report.loaded + report.failed.length === report.total;
    onMeshes({ ...report, failed: [...report.failed] });
  };
  const manager = new THREE.LoadingManager();
  const loader = new URDFLoader(manager);
  loader.packages = (pkg: string) => `package://${pkg}`;
  loader.loadMeshCb = (url, mgr, material, done) => {
    report.total += 1;
    const resolved = resolveUri(url);
    loadMesh(resolved, mgr, material, (mesh, err) => {
      if (err) {
        report.failed.push(`${resolved}: ${err.message}`);
        console.warn(`mesh failed: ${resolved}: ${err.message}`);
      } else report.loaded += 1;
      done(mesh);
      publish();
    });
  };
  const robot = loader.parse(urdf);
  publish();
  const dispose = () => {
    robot.traverse((o) => {
      const mesh = o as THREE.Mesh;
      if (!mesh.isMesh) return;
      mesh.geometry?.dispose();
      const materials = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
      materials.forEach((m) => m?.dispose());
    });
    robot.removeFromParent();
  };
  return { robot, dispose };
}
