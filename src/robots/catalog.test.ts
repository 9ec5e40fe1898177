import { describe, expect, it } from 'vitest';
import { findPreset, presetUrdfUrl, resolvePresetUri } from './catalog';

describe('robot catalog', () => {
  const panda = findPreset('panda')!;

  it('has the Panda preset with its URDF path', () => {
    expect(panda.name).toBe('Franka Panda');
    expect(presetUrdfUrl(panda)).toBe('/robots/panda/urdf/panda.urdf');
  });

  it('maps package:// mesh URIs to served URLs', () => {
    expect(resolvePresetUri(panda, 'package://example-robot-data/robots/panda_description/meshes/visual/link0.dae')).toBe(
      '/robots/panda/meshes/visual/link0.dae',
    );
    expect(resolvePresetUri(panda, '/elsewhere/mesh.stl')).toBe('/elsewhere/mesh.stl');
  });
});
