// Euler angles (roll, pitch, yaw, radians: the URDF "rpy" convention, R = Rz(yaw)·Ry(pitch)·Rx(roll))
// to and from quaternions [x, y, z, w]. The editor shows degrees; programs store quaternions.
import type { Quat, Vec3 } from '../solver/types';

export const DEG = Math.PI / 180;

export function eulerToQuat([roll, pitch, yaw]: Vec3): Quat {
  const [cr, sr] = [Math.cos(roll / 2), Math.sin(roll / 2)];
  const [cp, sp] = [Math.cos(pitch / 2), Math.sin(pitch / 2)];
  const [cy, sy] = [Math.cos(yaw / 2), Math.sin(yaw / 2)];
  return [sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy];
}

export function quatToEuler(q: Quat): Vec3 {
  const n = Math.hypot(...q) || 1;
  const [x, y, z, w] = q.map((v) => v / n);
  const roll = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const pitch = Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x))));
  const yaw = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return [roll, pitch, yaw];
}
