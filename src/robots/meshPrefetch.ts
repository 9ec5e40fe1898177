// A hook for starting a preset's mesh downloads early: the viewer registers how it loads meshes
// (src/sim/meshCache.ts), and loading a preset calls it as soon as the converted-mesh manifest is
// in, so meshes download and decode while the solver's parser checks the URDF. Names asked for
// before the viewer's code has loaded wait for it.
let prefetcher: ((urls: string[]) => void) | null = null;
let waiting: string[] = [];

export function setMeshPrefetcher(fn: (urls: string[]) => void) {
  prefetcher = fn;
  fn(waiting);
  waiting = [];
}

export function prefetchMeshes(urls: string[]) {
  if (prefetcher) prefetcher(urls);
  else waiting = urls; // only the newest robot's
}
