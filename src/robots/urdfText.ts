// URDF text before it reaches a parser: decoding bytes, repairing known exporter quirks, and
// pointing an error message at the line it is about. Pure functions (browser, Node, set-up).

import { positionOf, type TextPosition } from './textPosition';
import { findJointCycle, findUnbalancedTag, type Finding } from './urdfDiagnose';

/** Thrown for bytes that are not a URDF's text. */
export class UrdfTextError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'invalidUrdf';
  }
}

/** Offset of the first byte that breaks UTF-8, or -1 when all of `bytes` is valid UTF-8. */
export function firstInvalidUtf8(bytes: Uint8Array): number {
  for (let i = 0; i < bytes.length;) {
    const b = bytes[i];
    const extra = b < 0x80 ? 0 : b >= 0xc2 && b < 0xe0 ? 1 : b >= 0xe0 && b < 0xf0 ? 2 : b >= 0xf0 && b < 0xf5 ? 3 : -1;
    if (extra < 0 || i + extra >= bytes.length + (extra ? 0 : 1)) return i;
    for (let k = 1; k <= extra; k++) if ((bytes[i + k] & 0xc0) !== 0x80) return i;
    i += extra + 1;
  }
  return -1;
}

/** Decodes a URDF file's bytes as UTF-8, refusing (with the byte offset) anything that is not. */
export function decodeUrdfBytes(bytes: Uint8Array, fileName = 'the file'): string {
  const bad = firstInvalidUtf8(bytes);
  if (bad >= 0) {
    throw new UrdfTextError(`${fileName} is not UTF-8 text (invalid byte 0x${bytes[bad].toString(16).padStart(2, '0')} at offset ${bad}); save it as UTF-8`);
  }
  return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
}

const PREFIXED_ATTRIBUTE = /\s([A-Za-z_][\w.-]*):([\w.-]+)\s*=\s*("[^"]*"|'[^']*')/g;

/**
 * Removes attributes whose namespace prefix is never declared (e.g. airo-models' `drake:acceleration`),
 * which XML parsers reject as "unbound namespace prefix". Declared prefixes and `xml:`/`xmlns:` stay.
 * Returns the repaired text and what was removed (`prefix:name` each, deduplicated).
 */
export function stripUndeclaredPrefixedAttributes(text: string): { text: string; removed: string[] } {
  const declared = new Set(['xml', 'xmlns']);
  for (const m of text.matchAll(/\sxmlns:([\w.-]+)\s*=/g)) declared.add(m[1]);
  const removed = new Set<string>();
  const out = text.replace(PREFIXED_ATTRIBUTE, (whole, prefix: string, name: string) => {
    if (declared.has(prefix)) return whole;
    removed.add(`${prefix}:${name}`);
    return '';
  });
  return { text: out, removed: [...removed] };
}

function escapeRegExp(s: string): string {
  return s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
}

/**
 * Finds where in `text` an error message points: an explicit "Line: N, Column: M" (XML errors),
 * else the element named in quotes (`joint 'j1' …` → the `<joint name="j1"` tag; a quoted link name
 * → its `<link>` or the `link="…"` reference). Null when the message names nothing findable.
 */
export function locateUrdfError(text: string, message: string): TextPosition | null {
  const explicit = /line:?\s*(\d+)(?:,\s*column:?\s*(\d+))?/i.exec(message);
  if (explicit) return { line: Number(explicit[1]), column: Number(explicit[2] ?? 1) };
  const quoted = [...message.matchAll(/'([^']+)'/g)].map((m) => m[1]);
  const kinds = ['joint', 'link'];
  for (const name of quoted) {
    const n = escapeRegExp(name);
    const said = kinds.find((k) => new RegExp(`${k}\\s+'${n}'`, 'i').test(message));
    const patterns = [
      ...(said ? [new RegExp(`<${said}\\b[^>]*\\bname\\s*=\\s*["']${n}["']`)] : []),
      new RegExp(`<(?:joint|link)\\b[^>]*\\bname\\s*=\\s*["']${n}["']`),
      new RegExp(`\\b(?:link|joint)\\s*=\\s*["']${n}["']`),
    ];
    for (const p of patterns) {
      const m = p.exec(text);
      if (m) return positionOf(text, m.index);
    }
  }
  const number = /value (-?[\d.e+]+|inf|NaN)/i.exec(message);
  if (number) {
    const at = text.indexOf(number[1]);
    if (at >= 0) return positionOf(text, at);
  }
  return null;
}

/** Writes absurdly long numbers (e.g. 1e300 printed in full) in exponent form. */
export function shortenNumbers(message: string): string {
  return message.replace(/-?\d{16,}(\.\d+)?/g, (n) =>
    Number(n)
      .toExponential(3)
      .replace(/\.?0+e/, 'e'),
  );
}

/**
 * The parser's message made specific: "line N: …" in front when we can tell where (the parser's own
 * position, the element it names, the first badly nested tag, the joint closing a cycle), and what
 * we found appended.
 */
export function withLine(text: string, raw: string): { message: string; position: TextPosition | null } {
  const message = shortenNumbers(raw);
  if (/line:?\s*\d+/i.test(message)) return { message, position: locateUrdfError(text, message) };
  let finding: Finding | null = null;
  if (/nest|mismatch|unclosed|unexpected end|end of (file|stream)|closing tag/i.test(message)) finding = findUnbalancedTag(text);
  else if (/cycle/i.test(message)) finding = findJointCycle(text);
  else if (/no links|empty/i.test(message) && /<robot\b/.test(text))
    finding = { position: positionOf(text, text.search(/<robot\b/)), detail: 'add a <link> inside <robot>' };
  if (finding) return { message: `line ${finding.position.line}: ${message} (${finding.detail})`, position: finding.position };
  const position = locateUrdfError(text, message);
  return { message: position ? `line ${position.line}: ${message}` : message, position };
}
