// The JS half of `npm run fuzz`: every target at `count` cases, one line of figures each.
import { readFileSync } from 'node:fs';
import { loadSolverApi } from '../play/nodeSolver';
import { fuzzConstruct, fuzzParseProgram, fuzzSolve, fuzzUrdf, type FuzzReport } from './targets';

export async function runJsTargets(count: number, seed: number): Promise<boolean> {
  const api = await loadSolverApi();
  const program = readFileSync(new URL('../../public/examples/kiosk.brio.json', import.meta.url), 'utf8');
  const reports: FuzzReport[] = [
    fuzzSolve(api, seed, count),
    fuzzConstruct(api, seed, count),
    fuzzUrdf(api, seed, count),
    fuzzParseProgram(program, seed, count),
  ];
  for (const r of reports) {
    console.log(
      `${r.target}: ${r.cases} cases, ${r.accepted} accepted, ${r.refused} refused with a typed error, ${r.failures.length} broke the contract (${(r.ms / 1000).toFixed(1)} s)`,
    );
    for (const f of r.failures) console.log(`  ${f}`);
  }
  return reports.some((r) => r.failures.length > 0);
}
