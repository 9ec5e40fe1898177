// Node only (set-up time): converts an installed preset's visual meshes (DAE, STL, OBJ) to compact
// glTF binaries under robots/<id>/converted/, with a manifest mapping each original's served URL to
// its converted file. The viewer loads those; a file that cannot be converted faithfully (textures)
// stays out of the manifest and is loaded from the original. User-imported robots are never converted.
import { existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import * as THREE from 'three';
import { MTLLoader } from 'three/examples/jsm/loaders/MTLLoader.js';
import { presetFolder, presetResolver, presetUrdfUrl, type RobotPreset } from '../catalog';
import { meshExtension, parseMeshFile } from '../collision/meshPoints';
import { installNodeDomParser } from '../nodeDom';
import { readUrdfGeometry } from '../urdfGeometry';
import { partsToGlb } from './glb';
import { meshParts } from './meshParts';
import { simplifyPart } from './simplify';
import { cleanLoadedScene, treatColladaColoursAsLinear } from './sceneFixes';
import { CONVERTED_DIR, CONVERTED_FORMAT, type ConvertedManifest } from './converted';

const asArrayBuffer = (b: Buffer) => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;

/** The served URLs of the preset's visual meshes, each once. */
export function visualMeshUrls(urdf: string, resolve: (uri: string) => string): string[] {
  const urls = readUrdfGeometry(urdf).links.flatMap((l) => l.visuals.flatMap((v) => (v.geometry.type === 'mesh' ? [resolve(v.geometry.filename)] : [])));
  return [...new Set(urls)];
}

/** MTL textures are not loaded at set-up, only named: each stands for its served URL, which the viewer loads. */
function textureNamer(): THREE.LoadingManager {
  const manager = new THREE.LoadingManager();
  manager.addHandler(/./, { load: (url: string) => Object.assign(new THREE.Texture(), { userData: { url } }) } as unknown as THREE.Loader);
  return manager;
}

async function loadAsViewerDoes(file: string, url: string): Promise<{ root: THREE.Object3D; ownMaterials: boolean }> {
  const bytes = readFileSync(file);
  const ext = meshExtension(file);
  if (ext === 'obj') {
    const lib = /^mtllib\s+(.+)$/m.exec(bytes.toString('utf8'))?.[1].trim();
    const mtl = lib && join(dirname(file), lib);
    if (!mtl || !existsSync(mtl)) return { root: await parseMeshFile(asArrayBuffer(bytes), file), ownMaterials: false };
    const materials = new MTLLoader(textureNamer()).parse(readFileSync(mtl, 'utf8'), url.slice(0, url.lastIndexOf('/') + 1));
    materials.preload();
    return { root: await parseMeshFile(asArrayBuffer(bytes), file, materials), ownMaterials: true };
  }
  const root = await parseMeshFile(asArrayBuffer(bytes), file);
  if (ext === 'dae') {
    cleanLoadedScene(root);
    treatColladaColoursAsLinear(root);
  }
  return { root, ownMaterials: ext !== 'stl' };
}

/** Converts and writes the preset's meshes and manifest; returns a one-line summary. */
export async function writePresetConvertedMeshes(robotsDir: string, preset: RobotPreset, generator: number): Promise<string> {
  installNodeDomParser();
  const served = (url: string) => join(robotsDir, url.replace(/^\/robots\//, ''));
  const outDir = join(robotsDir, preset.id, CONVERTED_DIR);
  rmSync(outDir, { recursive: true, force: true });
  const manifest: ConvertedManifest = { format: CONVERTED_FORMAT, generator, files: {}, skipped: {} };
  if (preset.visuals !== 'primitives') {
    const urdf = readFileSync(served(presetUrdfUrl(preset)), 'utf8');
    const folder = presetFolder(preset);
    let before = 0;
    let after = 0;
    for (const url of visualMeshUrls(urdf, presetResolver(preset))) {
      if (!url.startsWith(folder)) continue;
      try {
        const { root, ownMaterials } = await loadAsViewerDoes(served(url), url);
        const glb = await partsToGlb(await Promise.all(meshParts(root, { ownMaterials }).map(simplifyPart)));
        const target = `${folder}${CONVERTED_DIR}/${url.slice(folder.length)}.glb`;
        mkdirSync(dirname(served(target)), { recursive: true });
        writeFileSync(served(target), glb);
        manifest.files[url] = target;
        before += readFileSync(served(url)).length;
        after += glb.length;
      } catch (e) {
        manifest.skipped[url] = e instanceof Error ? e.message : String(e);
      }
    }
    manifest.bytes = { original: before, converted: after };
  }
  mkdirSync(outDir, { recursive: true });
  writeFileSync(join(outDir, 'manifest.json'), JSON.stringify(manifest, null, 1));
  const n = Object.keys(manifest.files).length;
  const skipped = Object.keys(manifest.skipped).length;
  const mb = (b = 0) => (b / 1e6).toFixed(1);
  return `${preset.id}: ${n} meshes converted${manifest.bytes ? ` (${mb(manifest.bytes.original)} → ${mb(manifest.bytes.converted)} MB)` : ''}${skipped ? `, ${skipped} kept as they are` : ''}`;
}
