// Node only: gives Node the browser's XML parser and DOM classes (from jsdom), which urdf-loader,
// three's ColladaLoader and our URDF reader use. Used by the set-up step and the vitest suites.
import { JSDOM } from 'jsdom';

export function installNodeDomParser() {
  if (typeof globalThis.DOMParser !== 'undefined') return;
  const { window } = new JSDOM('');
  const g = globalThis as Record<string, unknown>;
  for (const name of ['DOMParser', 'Document', 'XMLDocument', 'Element', 'Node']) g[name] ??= (window as unknown as Record<string, unknown>)[name];
}
