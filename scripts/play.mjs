#!/usr/bin/env node
// Headless playback: `npm run play -- <program.brio.json> --events <events.json> --duration <s> --out <file.csv|json>`.
// Loads the TypeScript runner through Vite's module runner (the same sources the studio uses).
import { runnerImport } from 'vite';

const { module } = await runnerImport(new URL('./play/main.ts', import.meta.url).pathname, { configFile: false, logLevel: 'error' });
process.exitCode = await module.main(process.argv.slice(2));
