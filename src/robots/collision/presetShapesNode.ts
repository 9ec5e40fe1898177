// Node only (set-up time): writes robots/<id>/collision-shapes.json for an installed preset, so
// the browser and the headless runner get the same generated collision model without recomputing.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { presetResolver, presetUrdfUrl, type RobotPreset } from '../catalog';
import { installNodeDomParser } from '../nodeDom';
import { linkCollisionShapes } from './linkShapes';

export const COLLISION_SHAPES_FORMAT = 'brio.collision-shapes';

/** Generates and writes the preset's shapes; returns a one-line summary. */
export async function writePresetCollisionShapes(robotsDir: string, preset: RobotPreset): Promise<string> {
  installNodeDomParser();
  const served = (url: string) => join(robotsDir, url.replace(/^\/robots\//, ''));
  const urdf = readFileSync(served(presetUrdfUrl(preset)), 'utf8');
  const resolve = presetResolver(preset);
  const loadMesh = async (uri: string) => {
    const b = readFileSync(served(resolve(uri)));
    return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
  };
  const { shapes, warnings } = await linkCollisionShapes(urdf, { loadMesh, fitted: preset.visuals === 'primitives' });
  writeFileSync(
    join(robotsDir, preset.id, 'collision-shapes.json'),
    JSON.stringify({ format: COLLISION_SHAPES_FORMAT, version: 1, robot: preset.id, shapes, warnings }),
  );
  const hulls = shapes.filter((s) => s.type === 'ConvexHull').length;
  return `${preset.id}: ${hulls} hulls, ${shapes.length - hulls} fitted${warnings.length ? `, ${warnings.length} warnings` : ''}`;
}
