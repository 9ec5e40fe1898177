// ESLint (flat config), run by `npm run lint` and `npm test` with --max-warnings 0: the JS and
// typescript-eslint recommended rules and React's hooks rules. Layout is Prettier's job
// (`npm run format`); none of these rules is about layout, so the two never disagree.
// Not type-aware: the typed rules would need a TypeScript program per run (about 3× the time).
import js from '@eslint/js';
import { defineConfig } from 'eslint/config';
import reactHooks from 'eslint-plugin-react-hooks';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default defineConfig(
  // build outputs and installed data (ESLint does not read .gitignore)
  { ignores: ['dist/', 'solver-wasm/', 'robots/', 'test-results/', 'playwright-report/', '.venv/', '.venv-robot/'] },
  js.configs.recommended,
  tseslint.configs.recommended,
  reactHooks.configs.flat['recommended-latest'],
  {
    rules: {
      // `_name` marks a parameter kept for a signature, as tsc's noUnusedParameters reads it; a
      // rest sibling is how an object is copied without a key.
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', ignoreRestSiblings: true }],
    },
  },
  { files: ['src/**'], languageOptions: { globals: { ...globals.browser, ...globals.worker } } },
  { files: ['scripts/**', 'tests/**', 'e2e/**', '*.config.*'], languageOptions: { globals: globals.node } },
  // the studio bench's functions passed to page.evaluate run in the page
  { files: ['scripts/bench/studio/**'], languageOptions: { globals: { ...globals.node, ...globals.browser } } },
);
