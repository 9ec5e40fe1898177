// The meshes converted at set-up time (robots/<id>/converted/manifest.json): the viewer loads a
// preset's mesh from its converted file when the manifest lists one, else from the original.
import type { MeshResolver } from '../meshUri';

export const CONVERTED_DIR = 'converted';
export const CONVERTED_FORMAT = 'brio.converted-meshes';

export type ConvertedManifest = {
  format: typeof CONVERTED_FORMAT;
  generator: number;
  /** Served URL of an original mesh → served URL of its converted file. */
  files: Record<string, string>;
  /** Served URL of a mesh left as it is → why. */
  skipped: Record<string, string>;
  bytes?: { original: number; converted: number };
};

/** The manifest if `value` is one (else null: then every mesh loads from its original). */
export function readConvertedManifest(value: unknown): ConvertedManifest | null {
  const m = value as Partial<ConvertedManifest> | null;
  return m && m.format === CONVERTED_FORMAT && m.files && typeof m.files === 'object' ? (m as ConvertedManifest) : null;
}

/** `resolve`, then the converted file where the manifest has one. */
export function withConverted(resolve: MeshResolver, manifest: ConvertedManifest | null): MeshResolver {
  if (!manifest) return resolve;
  return (uri) => {
    const url = resolve(uri);
    return manifest.files[url] ?? url;
  };
}
