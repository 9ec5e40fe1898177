import { describe, expect, it } from 'vitest';
import { convexHullVertices } from './collision/convexHull';
import { quatFromZTo } from './collision/fittedShapes';
import { findJointCycle, findUnbalancedTag } from './urdfDiagnose';
import { firstInvalidUtf8, locateUrdfError, shortenNumbers, stripUndeclaredPrefixedAttributes } from './urdfText';

describe('URDF text helpers', () => {
  it('strips only attributes whose prefix is undeclared', () => {
    const text = '<robot xmlns:xacro="x"><limit drake:acceleration="2.5" xacro:keep="1" lower="0"/></robot>';
    const out = stripUndeclaredPrefixedAttributes(text);
    expect(out.text).toBe('<robot xmlns:xacro="x"><limit xacro:keep="1" lower="0"/></robot>');
    expect(out.removed).toEqual(['drake:acceleration']);
  });

  it('locates explicit positions and named elements', () => {
    const text = '<robot>\n<link name="a"/>\n<joint name="j" type="fixed">\n<parent link="a"/><child link="zz"/></joint></robot>';
    expect(locateUrdfError(text, 'Parse error; Line: 7, Column: 3')).toEqual({ line: 7, column: 3 });
    expect(locateUrdfError(text, "joint 'j' names link 'zz', which does not exist")?.line).toBe(3);
    expect(locateUrdfError(text, 'something vague')).toBeNull();
  });

  it('finds bad nesting and cycles itself', () => {
    expect(findUnbalancedTag('<a>\n<b>\n</a>')?.position.line).toBe(3);
    expect(findUnbalancedTag('<a>\n<b/>')?.detail).toBe('<a> is never closed');
    const cyc =
      '<joint name="p" type="fixed"><parent link="x"/><child link="y"/></joint><joint name="q" type="fixed"><parent link="y"/><child link="x"/></joint>';
    expect(findJointCycle(cyc)?.detail).toMatch(/closes the loop/);
  });

  it('validates UTF-8 byte by byte and shortens absurd numbers', () => {
    expect(firstInvalidUtf8(new TextEncoder().encode('café ✓'))).toBe(-1);
    expect(firstInvalidUtf8(new Uint8Array([0x61, 0xc3]))).toBe(1);
    expect(shortenNumbers(`value ${'1' + '0'.repeat(300)}`)).toBe('value 1e+300');
  });
});

describe('collision geometry', () => {
  it('hulls a cube to its 8 corners, scaled', () => {
    const pts: number[] = [];
    for (const x of [0, 1]) for (const y of [0, 1]) for (const z of [0, 1]) pts.push(x, y, z);
    pts.push(0.5, 0.5, 0.5);
    const hull = convexHullVertices(pts, [2, 1, 1]);
    expect(hull).toHaveLength(8);
    expect(hull).toContainEqual([2, 1, 1]);
    expect(() => convexHullVertices([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0])).toThrow();
  });

  it('turns +Z onto a direction', () => {
    const [x, y, z, w] = quatFromZTo([1, 0, 0]);
    expect(Math.hypot(x, y, z, w)).toBeCloseTo(1, 12);
    expect(y).toBeCloseTo(Math.SQRT1_2, 12);
    expect(w).toBeCloseTo(Math.SQRT1_2, 12);
  });
});
