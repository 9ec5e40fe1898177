// Node only: gives Node the browser's XML parser (from jsdom), which urdf-loader, three's
// ColladaLoader and our URDF reader use. Used by the set-up step and the vitest suites.
import { JSDOM } from 'jsdom';

export function installNodeDomParser() {
  if (typeof globalThis.DOMParser !== 'undefined') return;
  const { window } = new JSDOM('');
  globalThis.DOMParser = window.DOMParser as unknown as typeof DOMParser;
}
