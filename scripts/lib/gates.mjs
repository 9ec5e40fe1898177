// The static gates: ESLint, Prettier's check, rustfmt's check and clippy with warnings as errors.
// `npm test` counts each as one suite and `npm run lint` runs them alone. A failing gate prints
// what to fix: ESLint and clippy each finding with its file and line, Prettier and rustfmt the
// files they would change (`npm run format` changes them).
import { join } from 'node:path';

export function gates(root) {
  const bin = (name) => join(root, 'node_modules', '.bin', name);
  const cache = (name) => join(root, 'node_modules', '.cache', 'gates', name);
  const solver = join(root, 'solver-wasm');
  return [
    // Both cache their verdicts by file content (the rules are not type-aware, so a file's verdict
    // depends on it and the config only): a second run checks only what changed.
    {
      name: 'eslint',
      cmd: bin('eslint'),
      args: ['--max-warnings', '0', '--cache', '--cache-strategy', 'content', '--cache-location', cache('eslint'), '.'],
      cwd: root,
    },
    {
      name: 'prettier --check',
      cmd: bin('prettier'),
      args: ['--check', '--log-level', 'warn', '--cache', '--cache-strategy', 'content', '--cache-location', cache('prettier'), '.'],
      cwd: root,
    },
    { name: 'cargo fmt --check', cmd: 'cargo', args: ['fmt', '--all', '--check', '--', '--files-with-diff'], cwd: solver },
    {
      name: 'cargo clippy',
      cmd: 'cargo',
      args: ['clippy', '--workspace', '--all-targets', '--color', 'never', '--message-format', 'short', '--', '-D', 'warnings'],
      cwd: solver,
    },
  ];
}
