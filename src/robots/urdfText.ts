// URDF text before it reaches a parser: decoding bytes, repairing known exporter quirks, and
// pointing an error message at the line it is about. Pure functions (browser, Node, set-up).

export type TextPosition = { line: number; column: number };

/** Thrown for bytes that are not a URDF's text. */
export class UrdfTextError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'invalidUrdf';
  }
}

/** Decodes a URDF file's bytes as UTF-8, refusing (with the byte offset) anything that is not. */
export function decodeUrdfBytes(bytes: Uint8Array, fileName = 'the file'): string {
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    let at = 0;
    for (; at < bytes.length; at++) {
      try {
        new TextDecoder('utf-8', { fatal: true }).decode(bytes.subarray(0, at + 1), { stream: true });
      } catch {
        break;
      }
    }
    throw new UrdfTextError(`${fileName} is not UTF-8 text (invalid byte 0x${bytes[at]?.toString(16).padStart(2, '0') ?? '??'} at offset ${at}); save it as UTF-8`);
  }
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

/** 1-based line and column of a character offset. */
export function positionOf(text: string, offset: number): TextPosition {
  const before = text.slice(0, offset);
  const line = before.split('\n').length;
  return { line, column: offset - before.lastIndexOf('\n') };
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

/** The error message with "(line N)" appended when the text shows where it is and the message does not say. */
export function withLine(text: string, message: string): { message: string; position: TextPosition | null } {
  const position = locateUrdfError(text, message);
  if (!position || /line:?\s*\d+/i.test(message)) return { message, position };
  return { message: `line ${position.line}: ${message}`, position };
}
