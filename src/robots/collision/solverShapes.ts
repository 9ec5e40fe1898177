// The solver's share of the generated link shapes. Fitted shapes (robots without usable meshes)
// are drawn in full detail, but for collision a finger-sized capsule adds many pairs and no
// protection: shapes smaller than a body are dropped, and a link whose fitted capsules fan out to
// several children (a wrist to its fingers) gets one sphere around them. Convex hulls pass as they are.
import type { ShapeSpec, Vec3 } from '../../solver/types';

/** Fitted shapes whose largest extent is below this (metres) are not collision bodies. */
export const MIN_COLLISION_EXTENT = 0.05;
/** More fitted capsules than this on one link are merged into a sphere. */
const MAX_CAPSULES_PER_LINK = 2;

const isFitted = (s: ShapeSpec) => s.name.includes(':fit');

function extent(s: ShapeSpec): number {
  switch (s.type) {
    case 'Box':
      return Math.max(...s.size);
    case 'Sphere':
      return 2 * s.radius;
    case 'Capsule':
      return s.length + 2 * s.radius;
    case 'Cylinder':
      return Math.max(s.length, 2 * s.radius);
    case 'ConvexHull':
      return Infinity;
  }
}

/** A sphere around capsules of one link (their centres averaged; radius reaching every capsule's ends). */
function enclosingSphere(capsules: Extract<ShapeSpec, { type: 'Capsule' }>[], name: string): ShapeSpec {
  const centre = [0, 1, 2].map((k) => capsules.reduce((s, c) => s + c.pose.translation[k], 0) / capsules.length) as Vec3;
  const radius = Math.max(...capsules.map((c) => Math.hypot(...c.pose.translation.map((v, k) => v - centre[k])) + c.length / 2 + c.radius));
  return { name, frame: capsules[0].frame, pose: { translation: centre, rotation: [0, 0, 0, 1] }, type: 'Sphere', radius };
}

export function solverLinkShapes(shapes: ShapeSpec[]): ShapeSpec[] {
  const out: ShapeSpec[] = [];
  const capsulesByLink = new Map<string, Extract<ShapeSpec, { type: 'Capsule' }>[]>();
  for (const s of shapes) {
    if (!isFitted(s)) out.push(s);
    else if (extent(s) < MIN_COLLISION_EXTENT) continue;
    else if (s.type === 'Capsule') capsulesByLink.set(s.frame, [...(capsulesByLink.get(s.frame) ?? []), s]);
    else out.push(s);
  }
  for (const [link, capsules] of capsulesByLink) {
    if (capsules.length > MAX_CAPSULES_PER_LINK) out.push(enclosingSphere(capsules, `${link}:fit-merged`));
    else out.push(...capsules);
  }
  return out;
}
