// Robot presets (from robots/catalog.json) and where their files are served.
import catalogJson from '../../robots/catalog.json';
import { CONVERTED_DIR } from './meshes/converted';
import { servedResolver, type MeshResolver } from './meshUri';

export type RobotPreset = {
  id: string;
  name: string;
  /** URDF path inside the robot's folder. */
  urdf: string;
  /** `package://` prefix of the URDF's mesh URIs that maps to the robot's folder ('' if relative). */
  meshUriPrefix: string;
  license: string;
  endEffector: string;
  package: string;
  /** 'primitives': meshes not installed (license); the viewer draws fitted shapes. */
  visuals?: 'meshes' | 'primitives';
  transforms?: string[];
};

export const ROBOT_PRESETS: RobotPreset[] = catalogJson.robots as RobotPreset[];

export function findPreset(id: string): RobotPreset | undefined {
  return ROBOT_PRESETS.find((p) => p.id === id);
}

/** The served folder of a preset (`/robots/<id>/`). */
export function presetFolder(preset: RobotPreset): string {
  return `/robots/${preset.id}/`;
}

/** URL of a preset's URDF file. */
export function presetUrdfUrl(preset: RobotPreset): string {
  return `${presetFolder(preset)}${preset.urdf}`;
}

/** URL of the collision shapes generated for a preset at set-up time. */
export function presetCollisionUrl(preset: RobotPreset): string {
  return `${presetFolder(preset)}collision-shapes.json`;
}

/** URL of the manifest of the meshes converted for a preset at set-up time. */
export function presetConvertedUrl(preset: RobotPreset): string {
  return `${presetFolder(preset)}${CONVERTED_DIR}/manifest.json`;
}

/** Maps the mesh URIs of a preset's URDF to served URLs. */
export function presetResolver(preset: RobotPreset): MeshResolver {
  return servedResolver(presetUrdfUrl(preset), preset.meshUriPrefix ? { [preset.meshUriPrefix]: presetFolder(preset) } : {});
}

/** One mesh URI of a preset's URDF as a served URL. */
export function resolvePresetUri(preset: RobotPreset, uri: string): string {
  return presetResolver(preset)(uri);
}
