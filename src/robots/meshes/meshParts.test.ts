import * as THREE from 'three';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { partsToGlb } from './glb';
import { describeMaterial, materialFromDescription, meshParts, restoreDescribedMaterials } from './meshParts';
import { readConvertedManifest, withConverted } from './converted';

/** A DAE-like scene: a root in millimetres, rotated (urdf-loader resets that), with an offset child. */
function scene(materials: THREE.Material | THREE.Material[] = new THREE.MeshPhongMaterial({ color: 0x336699, shininess: 12, name: 'paint' })) {
  const root = new THREE.Group();
  root.scale.setScalar(0.001);
  root.rotation.x = Math.PI / 2;
  const box = new THREE.Mesh(new THREE.BoxGeometry(100, 200, 300), materials);
  box.position.set(1000, 0, 0);
  root.add(box);
  return root;
}

const worldBox = (o: THREE.Object3D) => new THREE.Box3().setFromObject(o);

describe('meshParts', () => {
  it('places the geometry as urdf-loader does: scale kept, root rotation and position reset', () => {
    const [p] = meshParts(scene(), { ownMaterials: true });
    const g = new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(p.positions, 3));
    g.computeBoundingBox();
    expect(g.boundingBox!.min.toArray().map((v) => +v.toFixed(6))).toEqual([0.95, -0.1, -0.15]);
    expect(g.boundingBox!.max.toArray().map((v) => +v.toFixed(6))).toEqual([1.05, 0.1, 0.15]);
    expect(p.indices.length).toBe(36); // 12 triangles, vertices merged
    expect(p.positions.length / 3).toBeLessThanOrEqual(24);
  });

  it('splits material groups into parts and describes each material exactly', () => {
    const mats = [new THREE.MeshPhongMaterial({ color: 0xff0000 }), new THREE.MeshLambertMaterial({ color: 0x00ff00, transparent: true, opacity: 0.5 })];
    const root = scene(mats);
    const box = root.children[0] as THREE.Mesh;
    box.geometry.clearGroups();
    box.geometry.addGroup(0, 18, 0);
    box.geometry.addGroup(18, 18, 1);
    const parts = meshParts(root, { ownMaterials: true });
    expect(parts.map((p) => p.indices.length)).toEqual([18, 18]);
    const back = parts.map((p) => materialFromDescription(p.material, null));
    expect(back[0]).toBeInstanceOf(THREE.MeshPhongMaterial);
    expect((back[0] as THREE.MeshPhongMaterial).color.getHex()).toBe(0xff0000);
    expect(back[1]).toBeInstanceOf(THREE.MeshLambertMaterial);
    expect([back[1].opacity, back[1].transparent]).toEqual([0.5, true]);
  });

  it('reverses the winding under a mirroring transform, and refuses textures and line strips', () => {
    const plain = meshParts(scene(), { ownMaterials: true })[0];
    const mirrored = scene();
    mirrored.scale.x = -0.001;
    const flipped = meshParts(mirrored, { ownMaterials: true })[0];
    expect(Array.from(flipped.indices.slice(0, 3))).toEqual([plain.indices[0], plain.indices[2], plain.indices[1]]);
    expect(describeMaterial(new THREE.MeshPhongMaterial({ map: new THREE.Texture() }))).toBeNull(); // a texture set-up did not name
    const strip = new THREE.Group().add(new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(1, 0, 0)])));
    expect(() => meshParts(strip, { ownMaterials: true })).toThrow(/line strip/);
  });

  it('survives the compact binary: same bounds and material, the URDF material where the file has none', async () => {
    const original = scene();
    const glb = await partsToGlb([...meshParts(original, { ownMaterials: true }), ...meshParts(scene(), { ownMaterials: false })]);
    const loader = new GLTFLoader().setMeshoptDecoder(MeshoptDecoder);
    const gltf = await loader.parseAsync(glb.buffer.slice(glb.byteOffset, glb.byteOffset + glb.byteLength) as ArrayBuffer, '');
    const urdf = new THREE.MeshPhongMaterial({ color: 0x123456 });
    restoreDescribedMaterials(gltf.scene, urdf);
    const meshes: THREE.Mesh[] = [];
    gltf.scene.traverse((o) => (o as THREE.Mesh).isMesh && meshes.push(o as THREE.Mesh));
    expect(meshes).toHaveLength(2);
    const own = meshes[0].material as THREE.MeshPhongMaterial;
    expect([own.type, own.color.getHex(), own.shininess, own.name]).toEqual(['MeshPhongMaterial', 0x336699, 12, 'paint']);
    expect(meshes[1].material).toBe(urdf);
    expect(meshes[1].userData.urdfMaterial).toBe(true);
    const b = worldBox(meshes[0]);
    expect(b.min.toArray().map((v) => +v.toFixed(5))).toEqual([0.95, -0.1, -0.15]);
    expect(meshes[0].geometry.getAttribute('normal')).toBeTruthy();
  });
});

describe('textured materials', () => {
  it('name their textures by served URL and keep the texture coordinates', () => {
    const map = Object.assign(new THREE.Texture(), { userData: { url: '/robots/x/visual/colour.png' }, colorSpace: THREE.SRGBColorSpace });
    map.repeat.set(2, 1);
    const desc = describeMaterial(new THREE.MeshPhongMaterial({ map, name: 'cable' }));
    expect(desc && 'maps' in desc && desc.maps?.map).toEqual({
      url: '/robots/x/visual/colour.png',
      colorSpace: 'srgb',
      repeat: [2, 1],
      offset: [0, 0],
      wrapS: THREE.ClampToEdgeWrapping,
      wrapT: THREE.ClampToEdgeWrapping,
    });
    const [part] = meshParts(scene(new THREE.MeshPhongMaterial({ map })), { ownMaterials: true });
    expect(part.uvs?.length).toBe((part.positions.length / 3) * 2);
    expect(meshParts(scene(), { ownMaterials: true })[0].uvs).toBeNull();
  });
});

describe('mesh prefetch', () => {
  it('keeps the newest names until the viewer registers, then passes them on', async () => {
    const { prefetchMeshes, setMeshPrefetcher } = await import('../meshPrefetch');
    prefetchMeshes(['/robots/a/1.glb']);
    prefetchMeshes(['/robots/b/1.glb']);
    const seen: string[][] = [];
    setMeshPrefetcher((urls) => seen.push(urls));
    prefetchMeshes(['/robots/c/1.glb']);
    expect(seen).toEqual([['/robots/b/1.glb'], ['/robots/c/1.glb']]);
  });
});

describe('converted manifest', () => {
  it('maps listed originals to their converted files and leaves the rest', () => {
    const manifest = readConvertedManifest({
      format: 'brio.converted-meshes',
      generator: 4,
      files: { '/robots/x/a.dae': '/robots/x/converted/a.dae.glb' },
      skipped: {},
    });
    const resolve = withConverted((uri) => uri.replace('package://x/', '/robots/x/'), manifest);
    expect(resolve('package://x/a.dae')).toBe('/robots/x/converted/a.dae.glb');
    expect(resolve('package://x/b.obj')).toBe('/robots/x/b.obj');
    expect(readConvertedManifest({ format: 'other' })).toBeNull();
  });
});
