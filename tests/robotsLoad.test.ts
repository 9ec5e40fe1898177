// Every preset loads through the real loader into the store, checked by the real wasm parser, with
// its generated collision shapes; broken URDFs each give a clear error and leave the robot loaded.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { applyRobot } from '../src/store/applyRobot';
import { ROBOT_PRESETS } from '../src/robots/catalog';
import { installNodeDomParser } from '../src/robots/nodeDom';
import { decodeUrdfBytes } from '../src/robots/urdfText';
import type { WasmApi } from '../src/solver/types';
import { useRobotStore } from '../src/store/robotStore';
import { loadWasm } from './helpers/wasm';

const root = new URL('../', import.meta.url);
let api: WasmApi;
const fetchBytes = async (url: string) => {
  const b = readFileSync(fileURLToPath(new URL(url.replace(/^\//, ''), root)));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
};
const deps = () => ({ fetchBytes, inspect: async (urdf: string) => api.inspectUrdf(urdf) });

beforeAll(async () => {
  installNodeDomParser();
  api = await loadWasm();
});

describe('presets', () => {
  it.each(ROBOT_PRESETS.map((p) => [p.id, p] as const))('%s loads, builds a solver and has its collision model', async (id, preset) => {
    expect(await applyRobot({ preset: id }, deps())).toBe(true);
    const s = useRobotStore.getState();
    expect(s.error).toBeNull();
    expect(s.presetId).toBe(id);
    expect(s.info!.links).toContain(preset.endEffector);
    expect(s.info!.jointNames.length).toBeGreaterThanOrEqual(6);
    const solver = new api.Solver({
      urdf: s.urdf!,
      objectives: [{ name: 'reach', kind: 'PositionMatch', link: preset.endEffector, weight: 1 }],
    });
    expect(solver.solve({ time: 0 }).frames.length).toBe(s.info!.links.length);
    solver.free();
    for (const shape of s.linkShapes) {
      expect(s.info!.links, shape.name).toContain(shape.frame);
      if (shape.type === 'ConvexHull') expect(shape.points.length).toBeGreaterThanOrEqual(4);
    }
    // Mesh-only collisions got hulls; robots whose meshes are not installed got fitted shapes.
    const expected = { ur3: 'ConvexHull', ur5: 'ConvexHull', ur10: 'ConvexHull', romeo: 'ConvexHull', pepper: 'Capsule', nao: 'Capsule' }[id];
    if (expected) expect(s.linkShapes.some((x) => x.type === expected)).toBe(true);
    expect(s.notices).toEqual([]);
  });
});

const good = readFileSync(fileURLToPath(new URL('robots/ur5/urdf/ur5_robot.urdf', root)), 'utf8');

describe('broken URDFs', () => {
  const cases: [string, string, RegExp, number | null][] = [
    ['an unclosed tag', '<robot name="r">\n  <link name="a">\n</robot>', /<\/robot> found where <link> \(opened on line 2\) should close/, 3],
    ['a joint naming a missing link', good.replace('<child link="forearm_link"/>', '<child link="forarm_link"/>'), /forarm_link.*does not exist/, null],
    [
      'a cycle',
      '<robot name="c">\n<link name="a"/>\n<link name="b"/>\n<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>\n<joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>\n</robot>',
      /cycle.*joint 'ab' closes the loop (a → b → a|b → a → b)/,
      4,
    ],
    ['no links', '<robot name="empty">\n</robot>', /no links/, 1],
    ['a huge number', good.replace('xyz="0.0 0.0 0.089159"', 'xyz="0.0 0.0 1e300"'), /out-of-range origin value 1e\+300/, null],
  ];
  it.each(cases)('%s gives a clear error and leaves the robot loaded', async (_what, urdf, pattern, line) => {
    expect(await applyRobot({ preset: 'ur5' }, deps())).toBe(true);
    expect(await applyRobot({ urdf, name: 'broken' }, deps())).toBe(false);
    const s = useRobotStore.getState();
    expect(s.error?.message).toMatch(pattern);
    expect(s.error?.message).toMatch(/line \d+|Line: \d+/i);
    if (line !== null) expect(s.errorPosition?.line).toBe(line);
    expect(s.presetId).toBe('ur5');
    expect(s.info?.name).toBe('ur5');
    expect(s.loading).toBe(false);
  });

  it('points a missing-link error at the joint that names it', async () => {
    const urdf = good.replace('<child link="forearm_link"/>', '<child link="forarm_link"/>');
    await applyRobot({ urdf, name: 'broken' }, deps());
    const line = urdf.split('\n').findIndex((l) => l.includes('forarm_link')) + 1;
    const pos = useRobotStore.getState().errorPosition!;
    expect(pos.line).toBeGreaterThan(line - 12);
    expect(pos.line).toBeLessThanOrEqual(line);
  });

  it('refuses non-UTF-8 bytes, naming the offset', () => {
    const bytes = new TextEncoder().encode('<robot name="r"><link name="café"/></robot>');
    const latin1 = new Uint8Array([...bytes.slice(0, 30), 0xe9, ...bytes.slice(30)]);
    expect(() => decodeUrdfBytes(latin1, 'r.urdf')).toThrow(/r\.urdf is not UTF-8 text \(invalid byte 0xe9 at offset 30\)/);
  });
});

describe('user URDFs', () => {
  it('loads airo-models style URDFs by stripping undeclared drake: attributes, saying so', async () => {
    const original = readFileSync(fileURLToPath(new URL('robots/ur5e/ur5e.urdf.orig', root)), 'utf8');
    expect(await applyRobot({ urdf: original, name: 'my UR5e' }, deps())).toBe(true);
    const s = useRobotStore.getState();
    expect(s.name).toBe('my UR5e');
    expect(s.notices[0]).toMatch(/drake:acceleration/);
    expect(s.urdf).not.toMatch(/drake:/);
  });
});
