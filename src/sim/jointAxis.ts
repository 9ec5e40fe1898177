// A joint's axis from the URDF text (in the joint frame, which is the child link's frame).
import type { Vec3 } from '../solver/types';

const cache = new Map<string, Map<string, Vec3>>();

export function jointAxes(urdf: string): Map<string, Vec3> {
  const hit = cache.get(urdf);
  if (hit) return hit;
  const axes = new Map<string, Vec3>();
  const doc = new DOMParser().parseFromString(urdf, 'application/xml');
  for (const joint of Array.from(doc.getElementsByTagName('joint'))) {
    const name = joint.getAttribute('name');
    if (!name) continue;
    const axis = Array.from(joint.children).find((c) => c.tagName === 'axis');
    const xyz = (axis?.getAttribute('xyz') ?? '1 0 0').trim().split(/\s+/).map(Number);
    const n = Math.hypot(xyz[0], xyz[1], xyz[2]);
    axes.set(name, n > 0 ? [xyz[0] / n, xyz[1] / n, xyz[2] / n] : [1, 0, 0]);
  }
  cache.clear();
  cache.set(urdf, axes);
  return axes;
}
