// The robot's whole collision model as the solver sees it: the URDF's own primitive collisions
// plus the generated link shapes (hulls of mesh collisions, fitted shapes).
import { readUrdfGeometry } from '../urdfGeometry';
import { solverLinkShapes } from './solverShapes';
import type { ShapeSpec } from '../../solver/types';

export function urdfPrimitiveShapes(urdf: string): ShapeSpec[] {
  const out: ShapeSpec[] = [];
  for (const link of readUrdfGeometry(urdf).links) {
    link.collisions.forEach((c, i) => {
      const base = { name: `${link.name}:urdf${i}`, frame: link.name, pose: c.origin };
      const g = c.geometry;
      if (g.type === 'box') out.push({ ...base, type: 'Box', size: g.size });
      else if (g.type === 'sphere') out.push({ ...base, type: 'Sphere', radius: g.radius });
      else if (g.type === 'cylinder') out.push({ ...base, type: 'Cylinder', radius: g.radius, length: g.length });
      else if (g.type === 'capsule') out.push({ ...base, type: 'Capsule', radius: g.radius, length: g.length });
    });
  }
  return out;
}

/** The solver's whole collision model: the URDF's primitives plus its share of the link shapes. */
export function robotCollisionShapes(urdf: string, linkShapes: ShapeSpec[]): ShapeSpec[] {
  return [...urdfPrimitiveShapes(urdf), ...solverLinkShapes(linkShapes)];
}
