#!/usr/bin/env node
// `npm run bench:studio [-- --base <git ref>] [-- --runs N] [-- --program] [-- --json] [-- --rebuild]`:
// drives the preview build in Chromium (Playwright's library, the tests' browser and flags) and prints,
// per preset and example, load to first robot drawn, preset switch time, long tasks (> 50 ms) on the
// main thread, rendered fps and worker fps during playback. `--program` does the same for a generated
// 200-state, 2 000-property program (plus compile time, adding a state and undoing: the page's first,
// AGAIN more, and at 100 %). With `--base`, the build of that commit is measured in the same run,
// alternating with this one; medians are printed.
import { chromium } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from './lib/chromium.mjs';
import { installProbe } from './bench/studio/probe.mjs';
import { AGAIN, median, programFixture, compileMs, runProgramMode } from './bench/studio/programMode.mjs';
import { firstLoad, playExample, switchPreset } from './bench/studio/scenarios.mjs';
import { baseBuild, currentBuild, preview } from './bench/studio/servers.mjs';

const args = process.argv.slice(2);
const opt = (name, fallback) => (args.includes(name) ? args[args.indexOf(name) + 1] : fallback);
const root = fileURLToPath(new URL('../', import.meta.url));
const runs = Number(opt('--runs', 3));
const programMode = args.includes('--program');
const log = (m) => process.stderr.write(`${m}\n`);
const catalog = JSON.parse(readFileSync(`${root}robots/catalog.json`, 'utf8'));
const EXAMPLES = [
  { title: 'Kiosk (Pepper)', robot: 'pepper' },
  { title: 'Cobot keyframes (Panda)', robot: 'panda' },
];

const builds = [currentBuild(root, args.includes('--rebuild'))];
if (opt('--base')) builds.unshift(baseBuild(root, opt('--base')));
const port = Number(process.env.BRIO_BENCH_PORT ?? 4261);
const servers = await Promise.all(builds.map((b, i) => preview(b, port + i)));
const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS, headless: true });
const samples = builds.map(() => new Map()); // row key → list of sample objects

async function onePage(url, fn) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 760 } });
  const page = await context.newPage();
  await page.addInitScript(installProbe);
  try {
    return await fn(page);
  } finally {
    await context.close();
  }
}
const add = (b, key, value) => samples[b].set(key, [...(samples[b].get(key) ?? []), value]);

const program = programMode ? programFixture(root) : null;
for (let run = 0; run < runs; run++) {
  for (let b = 0; b < builds.length; b++) {
    const { url } = servers[b];
    log(`run ${run + 1}/${runs}: ${builds[b].name}`);
    if (programMode) {
      const { fitted, again, zoomed } = await onePage(url, (page) => runProgramMode(page, url, program));
      add(b, 'program 200×10', fitted);
      add(b, `program 200×10, ${AGAIN} more adds`, again);
      add(b, 'program 200×10 at 100 %', zoomed);
      continue;
    }
    await onePage(url, async (page) => {
      add(b, 'first load (panda)', { load_ms: await firstLoad(page, url) });
      log(`  first load: ${samples[b].get('first load (panda)').at(-1).load_ms} ms`);
      // The first visit opens the Cobot example, whose Panda links no other robot has (the solver
      // refuses it there, so a switch would never show a solved frame): switch with a new program.
      await page.getByRole('button', { name: 'File ▾' }).click();
      await page.getByRole('menuitem', { name: 'New' }).click();
      const order = [...catalog.robots.filter((r) => r.id !== 'panda'), catalog.robots.find((r) => r.id === 'panda')];
      for (const preset of order) {
        add(b, `switch → ${preset.id}`, { load_ms: await switchPreset(page, preset) });
        log(`  switch → ${preset.id}: ${samples[b].get(`switch → ${preset.id}`).at(-1).load_ms} ms`);
      }
      for (const ex of EXAMPLES) {
        add(b, `example ${ex.title}`, await playExample(page, ex));
        log(`  example ${ex.title}: ${JSON.stringify(samples[b].get(`example ${ex.title}`).at(-1))}`);
      }
    });
  }
}
await browser.close();
servers.forEach((s) => s.stop());

function summarise(list) {
  const out = {};
  for (const key of Object.keys(list[0])) {
    const vals = list.map((s) => s[key]);
    out[key] = typeof vals[0] === 'object' ? summarise(vals) : median(vals);
  }
  return out;
}
const rows = [];
builds.forEach((build, b) => {
  for (const [key, list] of samples[b]) rows.push({ build: build.name, row: key, ...summarise(list) });
});
// Compile is pure TypeScript, timed in Node on this checkout's code (the same V8 as Chromium).
if (programMode) rows.push({ build: 'this', row: 'compile 200×10 (Node)', ...(await compileMs(root, program)) });
if (args.includes('--json')) rows.forEach((r) => console.log(JSON.stringify(r)));
else {
  const flat = rows.map((r) =>
    Object.fromEntries(
      Object.entries(r).flatMap(([k, v]) => (v && typeof v === 'object' ? Object.entries(v).map(([k2, v2]) => [`${k}.${k2}`, v2]) : [[k, v]])),
    ),
  );
  const cols = [...new Set(flat.flatMap((r) => Object.keys(r)))];
  console.log(`| ${cols.join(' | ')} |\n|${cols.map(() => '---').join('|')}|`);
  for (const r of flat) console.log(`| ${cols.map((c) => r[c] ?? '–').join(' | ')} |`);
  console.log(`\n(medians of ${runs} runs; load_ms: from navigation, the click, or the menu choice to the robot drawn with a solved frame)`);
}
