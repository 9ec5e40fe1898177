// Robot presets (from robots/catalog.json) and where their files are served.
import catalogJson from '../../robots/catalog.json';

export type RobotPreset = {
  id: string;
  name: string;
  urdf: string;
  meshUriPrefix: string;
  license: string;
  endEffector: string;
};

export const ROBOT_PRESETS: RobotPreset[] = catalogJson.robots;
export const DEFAULT_ROBOT_ID = 'panda';

export function findPreset(id: string): RobotPreset | undefined {
  return ROBOT_PRESETS.find((p) => p.id === id);
}

/** URL of a preset's URDF file. */
export function presetUrdfUrl(preset: RobotPreset): string {
  return `/robots/${preset.id}/${preset.urdf}`;
}

/**
 * Maps a mesh URI from a preset's URDF to a served URL: `package://…/<folder>/meshes/x.dae` →
 * `/robots/<id>/meshes/x.dae`. Other URIs are returned unchanged.
 */
export function resolvePresetUri(preset: RobotPreset, uri: string): string {
  return uri.startsWith(preset.meshUriPrefix) ? `/robots/${preset.id}/${uri.slice(preset.meshUriPrefix.length)}` : uri;
}
