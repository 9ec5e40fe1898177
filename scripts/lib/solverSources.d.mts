export function solverSourceDigest(root: string): string;
export const SOURCE_STAMP: string;
