// A place in a text by line and column: what URDF errors point at. On its own so the URDF text
// helpers and the diagnoses that use it (urdfText.ts, urdfDiagnose.ts) need not import each other.

export type TextPosition = { line: number; column: number };

/** 1-based line and column of a character offset. */
export function positionOf(text: string, offset: number): TextPosition {
  const before = text.slice(0, offset);
  const line = before.split('\n').length;
  return { line, column: offset - before.lastIndexOf('\n') };
}
