// Shapes fitted to a link when its meshes cannot be used (not installed, or failed): a capsule from
// the link's origin to each child joint's origin, and for a link with no such segment but a mass,
// the box with the same inertia. Used both as the solver's collision model and as the viewer's
// stand-in visuals (Pepper, NAO).
import type { Quat, ShapeSpec, Vec3 } from '../../solver/types';
import type { UrdfGeometryModel, UrdfLinkGeometry } from '../urdfGeometry';

const MIN_SEGMENT = 0.01; // shorter offsets are frames, not bodies
const clamp = (v: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, v));

/** The rotation taking +Z onto the unit direction of `d`. */
export function quatFromZTo(d: Vec3): Quat {
  const n = Math.hypot(d[0], d[1], d[2]);
  const [x, y, z] = [d[0] / n, d[1] / n, d[2] / n];
  if (z < -0.999999) return [1, 0, 0, 0];
  const q: Quat = [-y, x, 0, 1 + z]; // axis z × d, angle via half-vector
  const m = Math.hypot(...q);
  return [q[0] / m, q[1] / m, q[2] / m, q[3] / m];
}

function inertiaBox(link: UrdfLinkGeometry, name: string): ShapeSpec | null {
  const inertial = link.inertial;
  if (!inertial || !(inertial.mass > 1e-4)) return null;
  const { ixx, iyy, izz } = inertial.inertia;
  const m = inertial.mass;
  const edge = (a: number, b: number, c: number) => {
    const v = Math.sqrt(Math.max(0, (6 * (a + b - c)) / m));
    return Number.isFinite(v) ? clamp(v, 0.03, 0.5) : 0.05;
  };
  return { name, frame: link.name, pose: inertial.origin, type: 'Box', size: [edge(iyy, izz, ixx), edge(ixx, izz, iyy), edge(ixx, iyy, izz)] };
}

/** Whether a link or anything below it has mass (sensor and touch frames have none: no body to fit). */
function carriesMass(model: UrdfGeometryModel, name: string, seen = new Set<string>()): boolean {
  if (seen.has(name)) return false;
  seen.add(name);
  const link = model.links.find((l) => l.name === name);
  if ((link?.inertial?.mass ?? 0) > 1e-4) return true;
  return model.joints.some((j) => j.parent === name && carriesMass(model, j.child, seen));
}

/** Fitted shapes of one link (empty when the link is only a frame). */
export function fitLinkShapes(model: UrdfGeometryModel, link: UrdfLinkGeometry): ShapeSpec[] {
  const shapes: ShapeSpec[] = [];
  for (const j of model.joints) {
    if (j.parent !== link.name || !carriesMass(model, j.child)) continue;
    const t = j.origin.translation;
    const length = Math.hypot(t[0], t[1], t[2]);
    if (length < MIN_SEGMENT) continue;
    shapes.push({
      name: `${link.name}:fit${shapes.length}`,
      frame: link.name,
      pose: { translation: [t[0] / 2, t[1] / 2, t[2] / 2], rotation: quatFromZTo(t) },
      type: 'Capsule',
      radius: clamp(length * 0.22, 0.012, 0.06),
      length,
    });
  }
  if (shapes.length === 0) {
    const box = inertiaBox(link, `${link.name}:fit0`);
    if (box) shapes.push(box);
  }
  return shapes;
}
