import react from '@vitejs/plugin-react';
import { defineConfig } from 'vitest/config';
import { serveRobots } from './scripts/serveRobots.ts';

export default defineConfig({
  plugins: [react(), serveRobots('robots')],
  appType: 'mpa', // real 404s for missing files instead of index.html
  worker: { format: 'es' },
  build: { target: 'es2022', chunkSizeWarningLimit: 4000 },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
  test: {
    environment: 'node',
    include: ['src/**/*.test.ts', 'src/**/*.test.tsx', 'tests/**/*.test.ts'],
    testTimeout: 20000,
  },
});
