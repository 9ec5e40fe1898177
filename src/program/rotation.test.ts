import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../solver/types';
import { DEG, eulerToQuat, quatToEuler } from './rotation';

describe('Euler ↔ quaternion', () => {
  it('maps single-axis turns to the expected quaternions', () => {
    const s = Math.SQRT1_2;
    const close = (a: number[], b: number[]) => a.forEach((v, i) => expect(v).toBeCloseTo(b[i], 9));
    close(eulerToQuat([90 * DEG, 0, 0]), [s, 0, 0, s]);
    close(eulerToQuat([0, 90 * DEG, 0]), [0, s, 0, s]);
    close(eulerToQuat([0, 0, 90 * DEG]), [0, 0, s, s]);
    close(eulerToQuat([180 * DEG, 0, 0]), [1, 0, 0, 0]);
  });

  it('round-trips angles away from gimbal lock, and normalises input', () => {
    for (const e of [
      [10, 20, 30],
      [-45, 60, 170],
      [0, -80, -90],
    ] as Vec3[]) {
      const back = quatToEuler(eulerToQuat(e.map((v) => v * DEG) as Vec3)).map((v) => v / DEG);
      back.forEach((v, i) => expect(v).toBeCloseTo(e[i], 9));
    }
    quatToEuler([0, 0, 0, 2]).forEach((v) => expect(v).toBeCloseTo(0));
  });
});
