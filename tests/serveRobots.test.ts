// The robots middleware: serves installed robot files, passes module requests and committed files on to Vite.
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { routeRobotRequest } from '../scripts/serveRobots';

const base = mkdtempSync(join(tmpdir(), 'brio-serve-'));
const root = join(base, 'robots');
mkdirSync(join(root, 'panda', 'meshes'), { recursive: true });
mkdirSync(join(base, 'robots-secret'), { recursive: true });
writeFileSync(join(root, 'catalog.json'), '{}');
writeFileSync(join(root, 'panda', 'panda.urdf'), '<robot/>');
writeFileSync(join(root, 'panda', 'meshes', 'link 0.dae'), '');
writeFileSync(join(base, 'robots-secret', 'key.txt'), 'secret');

describe('routeRobotRequest', () => {
  it('serves a file inside an installed robot folder, spaces percent-encoded', () => {
    expect(routeRobotRequest(root, '/robots/panda/panda.urdf')).toEqual({ serve: join(root, 'panda', 'panda.urdf') });
    expect(routeRobotRequest(root, '/robots/panda/meshes/link%200.dae')).toEqual({ serve: join(root, 'panda', 'meshes', 'link 0.dae') });
  });

  it("passes Vite's module request for the committed catalog on (the blank-page bug)", () => {
    expect(routeRobotRequest(root, '/robots/catalog.json?import')).toBe('next');
    expect(routeRobotRequest(root, '/robots/catalog.json')).toBe('next');
    expect(routeRobotRequest(root, '/robots/panda/panda.urdf?raw')).toBe('next');
    expect(routeRobotRequest(root, '/src/main.tsx')).toBe('next');
  });

  it('answers 404 for missing files and for paths that leave the folder, sibling folders included', () => {
    expect(routeRobotRequest(root, '/robots/panda/missing.dae')).toMatchObject({ status: 404 });
    expect(routeRobotRequest(root, '/robots/nobody/x.urdf')).toMatchObject({ status: 404 });
    expect(routeRobotRequest(root, '/robots/../robots-secret/key.txt')).toMatchObject({ status: 404 });
    expect(routeRobotRequest(root, '/robots/%2e%2e/robots-secret/key.txt')).toMatchObject({ status: 404 });
    expect(routeRobotRequest(root, '/robots/panda/meshes')).toMatchObject({ status: 404 });
  });

  it('answers 400, without a stack trace or a server path, for a bad encoding', () => {
    const r = routeRobotRequest(root, '/robots/%E0%A4%A');
    expect(r).toMatchObject({ status: 400 });
    expect(JSON.stringify(r)).not.toContain(base);
  });
});
