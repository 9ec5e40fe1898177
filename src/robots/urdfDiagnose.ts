// Finds where a URDF error is when the parser did not say: the first badly nested tag, or the
// joint that closes a cycle. Pure string scanning (no DOM), so it works on any text.
import { positionOf, type TextPosition } from './textPosition';

export type Finding = { position: TextPosition; detail: string };

const TAG = /<!--[\s\S]*?-->|<\?[\s\S]*?\?>|<!\[CDATA\[[\s\S]*?\]\]>|<!DOCTYPE[^>]*>|<(\/?)([A-Za-z_][\w:.-]*)[^>]*?(\/?)>/g;

/** The first tag that breaks nesting: a close tag that does not match, or an opening tag never closed. */
export function findUnbalancedTag(text: string): Finding | null {
  const stack: { name: string; at: number }[] = [];
  for (const m of text.matchAll(TAG)) {
    const [, close, name, selfClose] = m;
    if (!name) continue;
    if (selfClose) continue;
    if (!close) {
      stack.push({ name, at: m.index });
      continue;
    }
    const open = stack.pop();
    if (!open) return { position: positionOf(text, m.index), detail: `</${name}> closes nothing` };
    if (open.name !== name) {
      const where = positionOf(text, open.at);
      return { position: positionOf(text, m.index), detail: `</${name}> found where <${open.name}> (opened on line ${where.line}) should close` };
    }
  }
  const open = stack.pop();
  return open ? { position: positionOf(text, open.at), detail: `<${open.name}> is never closed` } : null;
}

/** A joint whose parent/child links close a loop, with the loop spelled out. */
export function findJointCycle(text: string): Finding | null {
  const joints: { name: string; parent: string; child: string; at: number }[] = [];
  for (const m of text.matchAll(/<joint\b[^>]*\bname\s*=\s*["']([^"']*)["'][^>]*>([\s\S]*?)<\/joint>/g)) {
    const parent = /<parent\b[^>]*\blink\s*=\s*["']([^"']*)["']/.exec(m[2])?.[1];
    const child = /<child\b[^>]*\blink\s*=\s*["']([^"']*)["']/.exec(m[2])?.[1];
    if (parent !== undefined && child !== undefined) joints.push({ name: m[1], parent, child, at: m.index });
  }
  const parentJoint = new Map(joints.map((j) => [j.child, j]));
  for (const start of joints) {
    const path = [start.child];
    let link = start.parent;
    const seen = new Set([start.child]);
    while (!seen.has(link)) {
      seen.add(link);
      path.push(link);
      const up = parentJoint.get(link);
      if (!up) break;
      link = up.parent;
    }
    if (link === start.child) {
      const order = [...path].reverse();
      const loop = [...order, order[0]].join(' → ');
      return { position: positionOf(text, start.at), detail: `joint '${start.name}' closes the loop ${loop}` };
    }
  }
  return null;
}
