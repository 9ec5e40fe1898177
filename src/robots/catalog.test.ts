import { describe, expect, it } from 'vitest';
import { findPreset, presetUrdfUrl, ROBOT_PRESETS, resolvePresetUri } from './catalog';

describe('robot catalog', () => {
  const panda = findPreset('panda')!;

  it('lists the paper robots with unique ids, a URDF, an end effector and a license', () => {
    expect(ROBOT_PRESETS.map((p) => p.id)).toEqual(['panda', 'ur3', 'ur5', 'ur10', 'ur3e', 'ur5e', 'romeo', 'pepper', 'nao']);
    for (const p of ROBOT_PRESETS) {
      expect(p.urdf).toMatch(/\.urdf$/);
      expect(p.endEffector.length).toBeGreaterThan(0);
      expect(p.license.length).toBeGreaterThan(10);
    }
    expect(findPreset('pepper')?.visuals).toBe('primitives');
    expect(findPreset('nao')?.visuals).toBe('primitives');
  });

  it('uses the Panda URDF with primitive collisions', () => {
    expect(panda.name).toBe('Franka Panda');
    expect(presetUrdfUrl(panda)).toBe('/robots/panda/urdf/panda_collision.urdf');
  });

  it('maps package:// mesh URIs to served URLs', () => {
    expect(resolvePresetUri(panda, 'package://example-robot-data/robots/panda_description/meshes/visual/link0.dae')).toBe(
      '/robots/panda/meshes/visual/link0.dae',
    );
    expect(resolvePresetUri(panda, '/elsewhere/mesh.stl')).toBe('/elsewhere/mesh.stl');
  });

  it('resolves relative and pybullet-style URIs against the URDF', () => {
    const ur5e = findPreset('ur5e')!;
    expect(resolvePresetUri(ur5e, 'visual/base.obj')).toBe('/robots/ur5e/visual/base.obj');
    expect(resolvePresetUri(panda, 'package://meshes/visual/hand.dae')).toBe('/robots/panda/urdf/meshes/visual/hand.dae');
    expect(resolvePresetUri(panda, '../meshes/visual/hand.dae')).toBe('/robots/panda/meshes/visual/hand.dae');
  });
});
