import { zipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { openRobotFiles, pickUrdf, unzipEntries } from './openRobotFiles';

const enc = (s: string) => new TextEncoder().encode(s);
const urdf = '<robot name="r"><link name="a"><visual><geometry><mesh filename="package://r/meshes/a.stl"/></geometry></visual></link></robot>';

describe('opening a robot the user brings', () => {
  it('finds the URDF in a zip and turns the meshes into URLs', async () => {
    const zip = zipSync({ 'r/urdf/r.urdf': enc(urdf), 'r/meshes/a.stl': enc('solid a\nendsolid a\n'), 'r/': new Uint8Array() });
    const file = new File([zip], 'r.zip');
    const opened = await openRobotFiles([file], (_b, path) => `blob:${path}`);
    expect(opened.name).toBe('r');
    expect(opened.urdf).toBe(urdf);
    expect([...opened.files]).toEqual([['r/meshes/a.stl', 'blob:r/meshes/a.stl']]);
  });

  it('prefers the shallowest URDF and lists the others', () => {
    const picked = pickUrdf([
      { path: 'x/deep/b.urdf', bytes: enc(urdf) },
      { path: 'x/a.urdf', bytes: enc(urdf) },
    ]);
    expect(picked.urdf.path).toBe('x/a.urdf');
    expect(picked.others).toEqual(['x/deep/b.urdf']);
  });

  it('says what is wrong with no URDF, a broken zip, or non-UTF-8 text', async () => {
    expect(() => pickUrdf([{ path: 'm/a.stl', bytes: enc('') }])).toThrow('no .urdf file among the 1 file given (m/a.stl)');
    expect(() => unzipEntries(enc('not a zip'), 'bad.zip')).toThrow(/bad\.zip is not a readable zip archive/);
    const latin1 = new File([new Uint8Array([0x3c, 0x72, 0xe9, 0x3e])], 'x.urdf');
    await expect(openRobotFiles([latin1], () => '')).rejects.toThrow('x.urdf is not UTF-8 text (invalid byte 0xe9 at offset 2)');
  });
});
