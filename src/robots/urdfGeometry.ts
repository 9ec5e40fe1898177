// Reads the geometric parts of a URDF (link visuals, collisions, inertials; joint origins) with the
// DOM's XML parser, for the viewer's fitted shapes and the collision-shape generator. Kinematic
// truth (validation, FK) stays with the solver's own parser; this reader only looks.
import { eulerToQuat } from '../program/rotation';
import type { Transform, Vec3 } from '../solver/types';

export type UrdfGeometry =
  | { type: 'box'; size: Vec3 }
  | { type: 'sphere'; radius: number }
  | { type: 'cylinder'; radius: number; length: number }
  | { type: 'capsule'; radius: number; length: number }
  | { type: 'mesh'; filename: string; scale: Vec3 };

export type UrdfElement = { origin: Transform; geometry: UrdfGeometry };

export type UrdfLinkGeometry = {
  name: string;
  visuals: UrdfElement[];
  collisions: UrdfElement[];
  inertial: { origin: Transform; mass: number; inertia: { ixx: number; iyy: number; izz: number } } | null;
};

export type UrdfJointGeometry = { name: string; parent: string; child: string; origin: Transform };

export type UrdfGeometryModel = { links: UrdfLinkGeometry[]; joints: UrdfJointGeometry[] };

function tuple(s: string | null, fallback: Vec3): Vec3 {
  if (!s || !s.trim()) return fallback;
  const v = s.trim().split(/\s+/).map(Number);
  return v.length === 3 && v.every(Number.isFinite) ? [v[0], v[1], v[2]] : fallback;
}

function child(el: Element, tag: string): Element | null {
  for (const c of Array.from(el.children)) if (c.tagName === tag) return c;
  return null;
}

function origin(el: Element): Transform {
  const o = child(el, 'origin');
  return { translation: tuple(o?.getAttribute('xyz') ?? null, [0, 0, 0]), rotation: eulerToQuat(tuple(o?.getAttribute('rpy') ?? null, [0, 0, 0])) };
}

function num(el: Element | null, attr: string): number {
  return Number(el?.getAttribute(attr) ?? NaN);
}

function geometry(el: Element): UrdfGeometry | null {
  const g = child(el, 'geometry')?.children[0];
  if (!g) return null;
  switch (g.tagName) {
    case 'box':
      return { type: 'box', size: tuple(g.getAttribute('size'), [0, 0, 0]) };
    case 'sphere':
      return { type: 'sphere', radius: num(g, 'radius') };
    case 'cylinder':
      return { type: 'cylinder', radius: num(g, 'radius'), length: num(g, 'length') };
    case 'capsule':
      return { type: 'capsule', radius: num(g, 'radius'), length: num(g, 'length') };
    case 'mesh':
      return { type: 'mesh', filename: g.getAttribute('filename') ?? '', scale: tuple(g.getAttribute('scale'), [1, 1, 1]) };
    default:
      return null;
  }
}

function elements(link: Element, tag: string): UrdfElement[] {
  const out: UrdfElement[] = [];
  for (const c of Array.from(link.children)) {
    if (c.tagName !== tag) continue;
    const g = geometry(c);
    if (g) out.push({ origin: origin(c), geometry: g });
  }
  return out;
}

function inertial(link: Element): UrdfLinkGeometry['inertial'] {
  const el = child(link, 'inertial');
  if (!el) return null;
  const i = child(el, 'inertia');
  return { origin: origin(el), mass: num(child(el, 'mass'), 'value'), inertia: { ixx: num(i, 'ixx'), iyy: num(i, 'iyy'), izz: num(i, 'izz') } };
}

/** Parses URDF text; throws when the XML itself is unreadable (the solver's parser says more). */
export function readUrdfGeometry(urdf: string): UrdfGeometryModel {
  const doc = new DOMParser().parseFromString(urdf, 'application/xml');
  const robot = doc.documentElement;
  if (!robot || robot.tagName !== 'robot' || doc.getElementsByTagName('parsererror').length) {
    throw new Error('the URDF is not readable XML with a <robot> element');
  }
  const links: UrdfLinkGeometry[] = [];
  const joints: UrdfJointGeometry[] = [];
  for (const el of Array.from(robot.children)) {
    if (el.tagName === 'link') {
      links.push({ name: el.getAttribute('name') ?? '', visuals: elements(el, 'visual'), collisions: elements(el, 'collision'), inertial: inertial(el) });
    } else if (el.tagName === 'joint') {
      joints.push({
        name: el.getAttribute('name') ?? '',
        parent: child(el, 'parent')?.getAttribute('link') ?? '',
        child: child(el, 'child')?.getAttribute('link') ?? '',
        origin: origin(el),
      });
    }
  }
  return { links, joints };
}
