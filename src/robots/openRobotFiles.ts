// A robot the user brings: a .urdf file, a folder (URDF + meshes) or a zip of one. Finds the URDF,
// decodes it strictly as UTF-8, and turns every other file into an object URL for the mesh resolver.
import { unzipSync } from 'fflate';
import { decodeUrdfBytes, UrdfTextError } from './urdfText';

export type OpenedRobot = { name: string; urdf: string; urdfPath: string; files: Map<string, string>; otherUrdfs: string[] };

type Entry = { path: string; bytes: Uint8Array };

/** The entries of a zip archive (directories and macOS metadata skipped). */
export function unzipEntries(bytes: Uint8Array, zipName = 'the zip file'): Entry[] {
  let files: Record<string, Uint8Array>;
  try {
    files = unzipSync(bytes);
  } catch (e) {
    throw new UrdfTextError(`${zipName} is not a readable zip archive (${e instanceof Error ? e.message : String(e)})`);
  }
  return Object.entries(files)
    .filter(([path]) => !path.endsWith('/') && !path.startsWith('__MACOSX/'))
    .map(([path, b]) => ({ path, bytes: b }));
}

/** Picks the URDF among the entries: the shallowest `.urdf`, in name order. */
export function pickUrdf(entries: Entry[]): { urdf: Entry; others: string[] } {
  const urdfs = entries
    .filter((e) => /\.urdf$/i.test(e.path))
    .sort((a, b) => a.path.split('/').length - b.path.split('/').length || a.path.localeCompare(b.path));
  if (urdfs.length === 0) {
    throw new UrdfTextError(
      `no .urdf file among the ${entries.length} file${entries.length === 1 ? '' : 's'} given${
        entries.length
          ? ` (${entries
              .slice(0, 3)
              .map((e) => e.path)
              .join(', ')}${entries.length > 3 ? ', …' : ''})`
          : ''
      }`,
    );
  }
  return { urdf: urdfs[0], others: urdfs.slice(1).map((u) => u.path) };
}

/** Opens what was picked or dropped. `makeUrl` turns bytes into a fetchable URL (object URLs in the browser). */
export async function openRobotFiles(picked: File[], makeUrl: (bytes: Uint8Array, path: string) => string): Promise<OpenedRobot> {
  const entries: Entry[] = [];
  for (const f of picked) {
    const bytes = new Uint8Array(await f.arrayBuffer());
    const path = (f as File & { webkitRelativePath?: string }).webkitRelativePath || f.name;
    if (/\.zip$/i.test(f.name)) entries.push(...unzipEntries(bytes, f.name));
    else entries.push({ path, bytes });
  }
  const { urdf, others } = pickUrdf(entries);
  const text = decodeUrdfBytes(urdf.bytes, urdf.path);
  const files = new Map<string, string>();
  for (const e of entries) if (e !== urdf) files.set(e.path, makeUrl(e.bytes, e.path));
  const name = urdf.path
    .split('/')
    .pop()!
    .replace(/\.urdf$/i, '');
  return { name, urdf: text, urdfPath: urdf.path, files, otherUrdfs: others };
}
