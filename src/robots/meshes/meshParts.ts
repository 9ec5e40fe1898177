// A loaded mesh file as plain parts for conversion to a compact binary (set-up time), and the way
// back: each part keeps its geometry placed as urdf-loader places the file inside its link, and a
// description of its three.js material, so the converted file draws exactly as the original did.
import * as THREE from 'three';
import { mergeVertices } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { placeAsUrdfLoader } from '../collision/meshPoints';

const MATERIAL_TYPES = ['MeshPhongMaterial', 'MeshLambertMaterial', 'MeshStandardMaterial', 'MeshBasicMaterial', 'LineBasicMaterial'] as const;
type MaterialType = (typeof MATERIAL_TYPES)[number];
type Rgb = [number, number, number];
const MAP_SLOTS = ['map', 'normalMap', 'bumpMap', 'specularMap', 'emissiveMap', 'alphaMap'] as const;
type MapSlot = (typeof MAP_SLOTS)[number];

/** A texture by its served URL (set-up tags each texture it meets with `userData.url`). */
export type TextureDescription = { url: string; colorSpace: string; repeat: [number, number]; offset: [number, number]; wrapS: number; wrapT: number };

/** A part's material: three's own (class and colours, in the working colour space) or the URDF's. */
export type MaterialDescription =
  | { urdf: true }
  | {
      type: MaterialType;
      name: string;
      color: Rgb;
      emissive?: Rgb;
      specular?: Rgb;
      shininess?: number;
      roughness?: number;
      metalness?: number;
      opacity: number;
      transparent: boolean;
      side: THREE.Side;
      flatShading: boolean;
      vertexColors: boolean;
      maps?: Partial<Record<MapSlot, TextureDescription>>;
      bumpScale?: number;
    };

export type MeshPart = {
  name: string;
  /** Triangles, or line segments (index pairs; OBJ files have a few). */
  mode: 'triangles' | 'lines';
  positions: Float32Array;
  normals: Float32Array | null;
  colors: Float32Array | null;
  /** Texture coordinates, kept for parts whose material has textures. */
  uvs: Float32Array | null;
  indices: Uint32Array;
  material: MaterialDescription;
};

const rgb = (c: THREE.Color): Rgb => [c.r, c.g, c.b];

function describeTexture(t: THREE.Texture): TextureDescription | null {
  const url = t.userData?.url as string | undefined;
  return url ? { url, colorSpace: t.colorSpace, repeat: [t.repeat.x, t.repeat.y], offset: [t.offset.x, t.offset.y], wrapS: t.wrapS, wrapT: t.wrapT } : null;
}

/** Describes `m`; null when it cannot be reproduced from the description (untagged textures, other classes). */
export function describeMaterial(m: THREE.Material): MaterialDescription | null {
  const type = MATERIAL_TYPES.find((t) => m.type === t);
  const any = m as THREE.Material & Partial<THREE.MeshPhongMaterial & THREE.MeshStandardMaterial>;
  if (!type) return null;
  const maps: Partial<Record<MapSlot, TextureDescription>> = {};
  for (const slot of MAP_SLOTS) {
    const t = (any as Partial<Record<MapSlot, THREE.Texture | null>>)[slot];
    if (!t) continue;
    const d = describeTexture(t);
    if (!d) return null;
    maps[slot] = d;
  }
  return {
    type,
    name: m.name,
    color: rgb(any.color!),
    opacity: m.opacity,
    transparent: m.transparent,
    side: m.side,
    flatShading: Boolean(any.flatShading),
    vertexColors: m.vertexColors,
    ...(any.emissive ? { emissive: rgb(any.emissive) } : {}),
    ...(type === 'MeshPhongMaterial' ? { specular: rgb(any.specular!), shininess: any.shininess } : {}),
    ...(type === 'MeshStandardMaterial' ? { roughness: any.roughness, metalness: any.metalness } : {}),
    ...(Object.keys(maps).length ? { maps, bumpScale: any.bumpScale } : {}),
  };
}

function loadTexture(d: TextureDescription): THREE.Texture {
  const t = new THREE.TextureLoader().load(d.url);
  t.colorSpace = d.colorSpace as THREE.ColorSpace;
  t.repeat.set(...d.repeat);
  t.offset.set(...d.offset);
  t.wrapS = d.wrapS as THREE.Wrapping;
  t.wrapT = d.wrapT as THREE.Wrapping;
  return t;
}

/** The material a description stands for; `urdf` is the URDF's material for `{ urdf: true }` parts. */
export function materialFromDescription(d: MaterialDescription, urdf: THREE.Material | null): THREE.Material {
  if ('urdf' in d) return urdf ?? new THREE.MeshStandardMaterial({ color: 0xb8bec8 });
  const m = new THREE[d.type]({ name: d.name, opacity: d.opacity, transparent: d.transparent, side: d.side, vertexColors: d.vertexColors });
  const any = m as THREE.Material & Partial<THREE.MeshPhongMaterial & THREE.MeshStandardMaterial>;
  any.color!.setRGB(...d.color);
  if (d.emissive && any.emissive) any.emissive.setRGB(...d.emissive);
  if (d.specular && any.specular) any.specular.setRGB(...d.specular);
  if (d.shininess !== undefined) any.shininess = d.shininess;
  if (d.roughness !== undefined) any.roughness = d.roughness;
  if (d.metalness !== undefined) any.metalness = d.metalness;
  if ('flatShading' in any) any.flatShading = d.flatShading;
  if (d.bumpScale !== undefined) any.bumpScale = d.bumpScale;
  for (const [slot, t] of Object.entries(d.maps ?? {})) (any as unknown as Record<string, THREE.Texture>)[slot] = loadTexture(t);
  return m;
}

/** Gives every mesh of a loaded glTF scene whose material has `userData.brio` the material it describes. */
export function restoreDescribedMaterials(scene: THREE.Object3D, urdf: THREE.Material | null) {
  const made = new Map<string, THREE.Material>();
  scene.traverse((o) => {
    const mesh = o as THREE.Mesh;
    if (!mesh.material || Array.isArray(mesh.material)) return;
    const desc = mesh.material.userData?.brio as MaterialDescription | undefined;
    if (!desc) return;
    const key = JSON.stringify(desc);
    if (!made.has(key)) made.set(key, materialFromDescription(desc, urdf));
    mesh.material.dispose();
    mesh.material = made.get(key)!;
    if ('urdf' in desc) mesh.userData.urdfMaterial = true;
  });
}

function part(name: string, mode: MeshPart['mode'], geometry: THREE.BufferGeometry, material: MaterialDescription, flip: boolean): MeshPart {
  const merged = mergeVertices(geometry);
  const index = Uint32Array.from(merged.index!.array);
  if (flip && mode === 'triangles') for (let i = 0; i < index.length; i += 3) [index[i + 1], index[i + 2]] = [index[i + 2], index[i + 1]];
  const attr = (n: string) => (merged.getAttribute(n) ? Float32Array.from(merged.getAttribute(n).array) : null);
  const own = 'urdf' in material ? null : material;
  return {
    name,
    positions: attr('position')!,
    normals: attr('normal'),
    colors: own?.vertexColors ? attr('color') : null,
    uvs: own?.maps ? attr('uv') : null,
    indices: index,
    material,
    mode,
  };
}

/**
 * The meshes under `root`, each material group a part, placed as urdf-loader places `root`.
 * `ownMaterials: false` means the viewer gives these meshes the URDF's material (STL, OBJ without MTL).
 * Throws when something would not survive the conversion (a texture, lines, an unknown material).
 */
export function meshParts(root: THREE.Object3D, { ownMaterials }: { ownMaterials: boolean }): MeshPart[] {
  placeAsUrdfLoader(root);
  const parts: MeshPart[] = [];
  root.traverse((o) => {
    const lines = (o as THREE.LineSegments).isLineSegments;
    if (!lines && ((o as THREE.Line).isLine || (o as THREE.Points).isPoints)) throw new Error(`${o.name || 'an object'} is a line strip or points`);
    const mesh = o as THREE.Mesh;
    if (!mesh.isMesh && !lines) return;
    const flat = mesh.geometry.index ? mesh.geometry.toNonIndexed() : mesh.geometry.clone();
    flat.applyMatrix4(mesh.matrixWorld);
    for (const n of Object.keys(flat.attributes)) if (!['position', 'normal', 'color', 'uv'].includes(n)) flat.deleteAttribute(n);
    const flip = !lines && mesh.matrixWorld.determinant() < 0;
    const materials = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
    // three draws a single material over the whole geometry, groups or not
    const whole = [{ start: 0, count: flat.attributes.position.count, materialIndex: 0 }];
    const groups = Array.isArray(mesh.material) && flat.groups.length ? flat.groups : whole;
    for (const g of groups) {
      const m = materials[g.materialIndex ?? 0] ?? materials[0];
      const desc = ownMaterials ? describeMaterial(m) : { urdf: true as const };
      if (!desc) throw new Error(`material '${m.name}' (${m.type}) is not reproducible`);
      const count = Math.min(g.count, flat.attributes.position.count - g.start);
      const sub = new THREE.BufferGeometry();
      for (const [n, a] of Object.entries(flat.attributes)) {
        const size = a.itemSize;
        sub.setAttribute(n, new THREE.BufferAttribute((a.array as Float32Array).slice(g.start * size, (g.start + count) * size), size));
      }
      parts.push(part(mesh.name || 'mesh', lines ? 'lines' : 'triangles', sub, desc, flip));
    }
  });
  if (parts.length === 0) throw new Error('no meshes');
  return parts;
}
