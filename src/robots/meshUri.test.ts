import { describe, expect, it } from 'vitest';
import { fileSetResolver, relativeTo, servedResolver } from './meshUri';

describe('mesh URI resolution', () => {
  it('resolves relative paths with . and ..', () => {
    expect(relativeTo('/robots/x/urdf/r.urdf', '../meshes/a.stl')).toBe('/robots/x/meshes/a.stl');
    expect(relativeTo('/robots/x/r.urdf', './visual/a.obj')).toBe('/robots/x/visual/a.obj');
  });

  it('maps the longest matching package prefix first', () => {
    const r = servedResolver('/robots/a/urdf/a.urdf', { 'package://pkg/': '/robots/a/', 'package://pkg/deep/': '/robots/deep/' });
    expect(r('package://pkg/deep/m.dae')).toBe('/robots/deep/m.dae');
    expect(r('package://pkg/m.dae')).toBe('/robots/a/m.dae');
    expect(r('https://example.invalid/m.dae')).toBe('https://example.invalid/m.dae');
  });

  it('finds user files by the longest shared tail, and names what it cannot find', () => {
    const files = new Map([
      ['robot/meshes/visual/base.dae', 'blob:1'],
      ['robot/meshes/collision/base.dae', 'blob:2'],
      ['robot/urdf/robot.urdf', 'blob:3'],
    ]);
    const r = fileSetResolver(files);
    expect(r('package://my_robot/meshes/collision/base.dae')).toBe('blob:2');
    expect(r('meshes/visual/base.dae')).toBe('blob:1');
    expect(r('file:///home/me/MESHES/VISUAL/BASE.DAE')).toBe('blob:1');
    expect(r('package://my_robot/meshes/elbow.stl')).toBe('missing:package://my_robot/meshes/elbow.stl');
  });
});
