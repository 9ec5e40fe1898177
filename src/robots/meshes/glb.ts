// Mesh parts ⇄ a compact glTF binary: meshopt-compressed buffers (EXT_meshopt_compression, normals
// octahedral-filtered), one node per part, each material described in its `extras.brio`. Written at
// set-up time with glTF-Transform; read in the browser by three's GLTFLoader with the meshopt decoder.
import { Document, NodeIO, Primitive, type Material } from '@gltf-transform/core';
import { EXTMeshoptCompression } from '@gltf-transform/extensions';
import { MeshoptEncoder } from 'meshoptimizer';
import type { MeshPart } from './meshParts';

export async function partsToGlb(parts: MeshPart[]): Promise<Uint8Array> {
  await MeshoptEncoder.ready;
  const doc = new Document();
  const buffer = doc.createBuffer();
  const scene = doc.createScene('mesh');
  const root = doc.createNode('root');
  scene.addChild(root);
  const materials = new Map<string, Material>();
  const accessor = (type: 'VEC2' | 'VEC3' | 'SCALAR', array: Float32Array | Uint32Array | Uint16Array) =>
    doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  for (const p of parts) {
    const key = JSON.stringify(p.material);
    let material = materials.get(key);
    if (!material) {
      material = doc.createMaterial('urdf' in p.material ? 'urdf' : p.material.name).setExtras({ brio: p.material });
      if (!('urdf' in p.material)) material.setBaseColorFactor([...p.material.color, p.material.opacity]).setMetallicFactor(0);
      materials.set(key, material);
    }
    const vertices = p.positions.length / 3;
    const prim = doc
      .createPrimitive()
      .setMaterial(material)
      .setMode(p.mode === 'lines' ? Primitive.Mode.LINES : Primitive.Mode.TRIANGLES)
      .setAttribute('POSITION', accessor('VEC3', p.positions))
      .setIndices(accessor('SCALAR', vertices < 65536 ? Uint16Array.from(p.indices) : p.indices));
    if (p.normals) prim.setAttribute('NORMAL', accessor('VEC3', p.normals));
    if (p.colors) prim.setAttribute('COLOR_0', accessor('VEC3', p.colors));
    if (p.uvs) prim.setAttribute('TEXCOORD_0', accessor('VEC2', p.uvs));
    root.addChild(doc.createNode(p.name).setMesh(doc.createMesh(p.name).addPrimitive(prim)));
  }
  doc.createExtension(EXTMeshoptCompression).setRequired(true).setEncoderOptions({ method: EXTMeshoptCompression.EncoderMethod.FILTER });
  const io = new NodeIO().registerExtensions([EXTMeshoptCompression]).registerDependencies({ 'meshopt.encoder': MeshoptEncoder });
  return io.writeBinary(doc);
}
