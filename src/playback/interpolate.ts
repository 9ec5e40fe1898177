// Interpolation of goals between two states during a blend: lerp for vectors and scalars, slerp
// (shortest arc) for rotations. `alpha` 0 gives `from`, 1 gives `to`, exactly.
import type { Goal, Quat, Vec3 } from '../solver/types';

export const lerp = (a: number, b: number, alpha: number): number => (alpha <= 0 ? a : alpha >= 1 ? b : a + (b - a) * alpha);

export const lerpVec3 = (a: Vec3, b: Vec3, alpha: number): Vec3 => [lerp(a[0], b[0], alpha), lerp(a[1], b[1], alpha), lerp(a[2], b[2], alpha)];

function normalize(q: Quat): Quat {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(n > 0) || !Number.isFinite(n)) throw new Error(`cannot interpolate the rotation [${q.join(', ')}]: it is not a unit quaternion`);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/** Spherical interpolation along the shorter arc; the end points are returned exactly as given. */
export function slerp(from: Quat, to: Quat, alpha: number): Quat {
  const a = normalize(from);
  let b = normalize(to);
  if (alpha <= 0) return from;
  if (alpha >= 1) return to;
  let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (dot < 0) {
    b = [-b[0], -b[1], -b[2], -b[3]];
    dot = -dot;
  }
  if (dot > 0.9995) {
    // Nearly the same rotation: a normalised lerp is exact enough and avoids dividing by sin(≈0).
    return normalize([lerp(a[0], b[0], alpha), lerp(a[1], b[1], alpha), lerp(a[2], b[2], alpha), lerp(a[3], b[3], alpha)]);
  }
  const theta = Math.acos(dot);
  const s = Math.sin(theta);
  const wa = Math.sin((1 - alpha) * theta) / s;
  const wb = Math.sin(alpha * theta) / s;
  return [wa * a[0] + wb * b[0], wa * a[1] + wb * b[1], wa * a[2] + wb * b[2], wa * a[3] + wb * b[3]];
}

/** Smooth 0→1 ramp with zero slope at both ends (so weights start and finish changing gently). */
export function smoothstep(x: number): number {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * (3 - 2 * x);
}

/** Interpolates two goals of the same objective. Goals of different types cannot blend: `to` wins. */
export function interpolateGoal(from: Goal, to: Goal, alpha: number): Goal {
  if (alpha >= 1 || from.type !== to.type) return to;
  if (alpha <= 0) return from;
  switch (to.type) {
    case 'Translation':
    case 'Size':
      return { type: to.type, value: lerpVec3((from as typeof to).value, to.value, alpha) };
    case 'Rotation':
      return { type: 'Rotation', value: slerp((from as typeof to).value, to.value, alpha) };
    case 'Scalar':
      return { type: 'Scalar', value: lerp((from as typeof to).value, to.value, alpha) };
    case 'Ellipse': {
      const f = from as typeof to;
      return {
        type: 'Ellipse',
        translation: lerpVec3(f.translation, to.translation, alpha),
        rotation: slerp(f.rotation, to.rotation, alpha),
        size: lerpVec3(f.size, to.size, alpha),
      };
    }
    case 'RotationRange': {
      const f = from as typeof to;
      return { type: 'RotationRange', rotation: slerp(f.rotation, to.rotation, alpha), delta: lerp(f.delta, to.delta, alpha) };
    }
    case 'ScalarRange': {
      const f = from as typeof to;
      return { type: 'ScalarRange', value: lerp(f.value, to.value, alpha), delta: lerp(f.delta, to.delta, alpha) };
    }
  }
}
