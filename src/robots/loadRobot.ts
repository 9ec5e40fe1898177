// Turns what a program names (a preset id, or an embedded URDF) into a loaded robot: URDF text,
// the solver's description of it, where its meshes are, and its generated collision shapes. Pure
// of React and of the worker (both are passed in), so Node tests drive it with the real wasm.
import type { ProgramRobot } from '../program/types';
import type { RobotInfo, ShapeSpec } from '../solver/types';
import { findPreset, presetCollisionUrl, presetConvertedUrl, presetResolver, presetUrdfUrl } from './catalog';
import { readConvertedManifest, withConverted } from './meshes/converted';
import { prefetchMeshes } from './meshPrefetch';
import { fileSetResolver, type MeshResolver } from './meshUri';
import type { TextPosition } from './textPosition';
import { stripUndeclaredPrefixedAttributes, withLine } from './urdfText';

export type LoadedRobot = {
  /** What was asked for (stored in the program). */
  source: ProgramRobot;
  name: string;
  presetId: string | null;
  urdf: string;
  info: RobotInfo;
  /** The link a reach demo or a new Position Match starts with. */
  endEffector: string;
  resolveMesh: MeshResolver;
  /** 'primitives': draw fitted shapes instead of meshes (not installed). */
  visuals: 'meshes' | 'primitives';
  /** Collision shapes beyond the URDF's primitives (hulls of mesh collisions, fitted shapes). */
  linkShapes: ShapeSpec[];
  /** Things that loaded but not as written (stripped attributes, unusable collision meshes). */
  notices: string[];
};

/** A robot that could not be loaded; `position` points into the URDF text when known. */
export class RobotLoadError extends Error {
  readonly kind: 'invalidUrdf' | 'emptyRobot' | 'unsupportedJoint' | 'invalidInput';
  readonly position: TextPosition | null;
  constructor(kind: RobotLoadError['kind'], message: string, position: TextPosition | null = null) {
    super(message);
    this.name = 'RobotLoadError';
    this.kind = kind;
    this.position = position;
  }
}

export type RobotLoadDeps = {
  fetchBytes: (url: string) => Promise<ArrayBuffer>;
  /** The solver's own parser (the worker's `inspectUrdf`); throws `{ kind, message }`-like errors. */
  inspect: (urdf: string) => Promise<RobotInfo>;
  /** Mesh files the user loaded with the URDF (path → URL), if any. */
  userFiles?: Map<string, string>;
};

const KINDS = ['invalidUrdf', 'emptyRobot', 'unsupportedJoint'] as const;

/** The browser's `RobotLoadDeps.fetchBytes`: a file served by the studio (Node callers read from disk). */
export async function fetchBytes(url: string): Promise<ArrayBuffer> {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  return res.arrayBuffer();
}

/** Runs the solver's parser on `urdf`, turning its error into a RobotLoadError with a line number. */
export async function inspectWithLines(urdf: string, inspect: RobotLoadDeps['inspect']): Promise<RobotInfo> {
  try {
    return await inspect(urdf);
  } catch (e) {
    const raw = e instanceof Error ? e.message : String(e);
    const kindOf = (e as { kind?: string; name?: string }).kind ?? (e as { name?: string }).name;
    const kind = (KINDS as readonly string[]).includes(kindOf ?? '') ? (kindOf as RobotLoadError['kind']) : 'invalidUrdf';
    const { message, position } = withLine(urdf, raw);
    throw new RobotLoadError(kind, message, position);
  }
}

async function fetchText(url: string, deps: RobotLoadDeps): Promise<string> {
  try {
    return new TextDecoder().decode(await deps.fetchBytes(url));
  } catch (e) {
    throw new RobotLoadError('invalidInput', `could not load ${url}: ${e instanceof Error ? e.message : String(e)}`);
  }
}

/** The link with the longest chain of joints from the root (a user URDF's likely tool). */
export function deepestLink(info: RobotInfo): string {
  const parentOf = new Map(info.joints.map((j) => [j.child, j.parent]));
  let best = info.rootLink;
  let bestDepth = -1;
  for (const link of info.links) {
    let depth = 0;
    for (let l = link; parentOf.has(l) && depth <= info.links.length; l = parentOf.get(l)!) depth++;
    if (depth > bestDepth) [best, bestDepth] = [link, depth];
  }
  return best;
}

/** A stable key for a program's robot choice (to tell whether it changed). */
export function robotKey(robot: ProgramRobot): string {
  return 'preset' in robot ? `preset:${robot.preset}` : `urdf:${robot.name}:${robot.urdf.length}:${robot.urdf.slice(0, 64)}:${robot.urdf.slice(-64)}`;
}

export async function loadRobot(source: ProgramRobot, deps: RobotLoadDeps): Promise<LoadedRobot> {
  if ('preset' in source) {
    const preset = findPreset(source.preset);
    if (!preset) throw new RobotLoadError('invalidInput', `there is no robot preset '${source.preset}'`);
    // Everything set-up wrote for the preset, fetched at once; the solver's parser runs meanwhile.
    const urdfText = fetchText(presetUrdfUrl(preset), deps);
    const [urdf, info, stored, converted] = await Promise.all([
      urdfText,
      urdfText.then((text) => inspectWithLines(text, deps.inspect)),
      fetchText(presetCollisionUrl(preset), deps).then((t) => JSON.parse(t) as { shapes: ShapeSpec[]; warnings: string[] }),
      fetchText(presetConvertedUrl(preset), deps).then((t) => {
        const manifest = readConvertedManifest(JSON.parse(t));
        prefetchMeshes(Object.values(manifest?.files ?? {}));
        return manifest;
      }),
    ]);
    return {
      source,
      name: preset.name,
      presetId: preset.id,
      urdf,
      info,
      endEffector: preset.endEffector,
      resolveMesh: withConverted(presetResolver(preset), converted),
      visuals: preset.visuals ?? 'meshes',
      linkShapes: stored.shapes,
      notices: stored.warnings,
    };
  }
  const repaired = stripUndeclaredPrefixedAttributes(source.urdf);
  const notices = repaired.removed.length ? [`removed attributes with an undeclared namespace: ${repaired.removed.join(', ')}`] : [];
  const urdf = repaired.text;
  const info = await inspectWithLines(urdf, deps.inspect);
  const resolveMesh = fileSetResolver(deps.userFiles ?? new Map());
  // Hull fitting (three.js mesh parsers) only for user robots: its own chunk, loaded when needed.
  const { linkCollisionShapes } = await import('./collision/linkShapes');
  const { shapes, warnings } = await linkCollisionShapes(urdf, { loadMesh: (uri) => deps.fetchBytes(resolveMesh(uri)) });
  return {
    source: { urdf, name: source.name },
    name: source.name || info.name,
    presetId: null,
    urdf,
    info,
    endEffector: deepestLink(info),
    resolveMesh,
    visuals: 'meshes',
    linkShapes: shapes,
    notices: [...notices, ...warnings],
  };
}
