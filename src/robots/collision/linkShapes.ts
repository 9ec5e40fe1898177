// The collision model the solver gets beyond the URDF's own primitives: a convex hull for each
// mesh-only collision, and fitted capsules/boxes where meshes are unavailable. One function for
// the browser (user URDFs, bytes fetched) and Node (set-up time, bytes read from disk).
import type { ShapeSpec } from '../../solver/types';
import { readUrdfGeometry } from '../urdfGeometry';
import { convexHullVertices } from './convexHull';
import { fitLinkShapes } from './fittedShapes';
import { meshPoints } from './meshPoints';

/** Fetches a mesh's bytes by the filename written in the URDF (`package://…` or relative). */
export type MeshBytesLoader = (filename: string) => Promise<ArrayBuffer>;

export type LinkShapes = { shapes: ShapeSpec[]; warnings: string[] };

export type LinkShapeOptions = {
  loadMesh: MeshBytesLoader;
  /** Fit shapes to every link instead of reading meshes (robots whose meshes are not installed). */
  fitted?: boolean;
};

export async function linkCollisionShapes(urdf: string, { loadMesh, fitted = false }: LinkShapeOptions): Promise<LinkShapes> {
  const model = readUrdfGeometry(urdf);
  const shapes: ShapeSpec[] = [];
  const warnings: string[] = [];
  const hulls = new Map<string, Promise<ReturnType<typeof convexHullVertices>>>();
  for (const link of model.links) {
    if (fitted) {
      shapes.push(...fitLinkShapes(model, link));
      continue;
    }
    let failed = false;
    for (const [i, c] of link.collisions.entries()) {
      if (c.geometry.type !== 'mesh') continue;
      const { filename, scale } = c.geometry;
      const key = `${filename}|${scale.join(',')}`;
      if (!hulls.has(key))
        hulls.set(
          key,
          loadMesh(filename)
            .then((bytes) => meshPoints(bytes, filename))
            .then((p) => convexHullVertices(p, scale)),
        );
      try {
        const points = await hulls.get(key)!;
        shapes.push({ name: `${link.name}:collision${i}`, frame: link.name, pose: c.origin, type: 'ConvexHull', points });
      } catch (e) {
        failed = true;
        warnings.push(`link '${link.name}': collision mesh ${filename} unusable (${e instanceof Error ? e.message : String(e)}); fitted shapes used instead`);
      }
    }
    if (failed) shapes.push(...fitLinkShapes(model, link));
  }
  return { shapes, warnings };
}
