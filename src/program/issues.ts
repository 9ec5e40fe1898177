// A problem found in a program file: where (a JSON path such as `$.states[2].items[0].goal`) and why.
import type { z } from 'zod';

export type FileIssue = { path: string; message: string };

export function formatPath(path: readonly PropertyKey[]): string {
  return path.reduce<string>(
    (acc, key) =>
      typeof key === 'number' ? `${acc}[${key}]` : /^[A-Za-z_$][\w$]*$/.test(String(key)) ? `${acc}.${String(key)}` : `${acc}[${JSON.stringify(String(key))}]`,
    '$',
  );
}

export function zodIssues(error: z.ZodError, prefix: readonly PropertyKey[] = []): FileIssue[] {
  return error.issues.map((i) => ({ path: formatPath([...prefix, ...i.path]), message: i.message }));
}
