/**
 * Determinism across engines: the kernel bundled once, run in real Chromium (a Web Worker, as the
 * app runs it) and in Node, must write the same tables byte for byte, under both physics profiles
 * (engine-off, engine-on, and a dispersed engine-on). V8's Math.sin/cos/exp/pow... differ between
 * Node 20 and Debian's Chromium in the last bit for a few percent of inputs, which is why the
 * kernel uses its own (worker/physics/det-math.ts). Cost: ~3 s.
 */
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'esbuild';
import { chromium, type Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CHROMIUM } from './helpers/app-harness.js';
import { FIXTURES, MJD_PIN, ROOT } from './helpers/cli.js';

interface Case {
  readonly name: string;
  readonly xml: string;
  readonly physics: 'osk-3.7' | 'corrected';
  readonly sets: readonly string[];
  readonly steps: number;
}

const ENTRY = `
import { loadSimulation } from './worker/kernel/simulation.ts';
import { SimLog } from './worker/kernel/log.ts';
import { profileByName } from './worker/kernel/profile.ts';
export function runCase(c) {
  const sim = loadSimulation(c.xml, 'input.xml', { profile: profileByName(c.physics), sets: c.sets, log: new SimLog('error'), now: () => 0 });
  let table = '';
  sim.onTable((chunk) => (table += chunk));
  sim.start();
  for (let i = 0; i < c.steps; i++) sim.step();
  sim.finish();
  // The whole final state too: the table logs only some columns (and, under corrected, only the logOutput window).
  const state = [];
  for (const name of sim.instances.names()) {
    const target = sim.instances.get(name).target;
    for (const v of Object.keys(sim.instances.get(name).variables)) state.push(name + '.' + v + '=' + JSON.stringify(target[v]));
  }
  return table + state.join(String.fromCharCode(10));
}
`;

async function bundle(format: 'esm' | 'iife'): Promise<string> {
  const r = await build({ stdin: { contents: ENTRY, resolveDir: ROOT, loader: 'ts' }, bundle: true, format, globalName: 'osk', platform: 'browser', write: false, logLevel: 'warning' });
  return r.outputFiles[0]!.text;
}

const fixture = (name: string) => readFileSync(join(FIXTURES, name, 'input.xml'), 'utf8');
const DISPERSED = ['00_HPBottle.ptotal=240', '01_HPBottle.ptotal=240', '21_EngineController.controlRangeMin=0.35', '17_Tank.TANFOX=291', '20_Engine.alt=590000'];
const CASES: Case[] = (['osk-3.7', 'corrected'] as const).flatMap((physics) => [
  { name: `${physics} engine-off-2012`, xml: fixture('engine-off-2012'), physics, sets: [MJD_PIN], steps: 300 },
  { name: `${physics} engine-on`, xml: fixture('engine-on'), physics, sets: [MJD_PIN], steps: 200 },
  { name: `${physics} engine-on dispersed`, xml: fixture('engine-on'), physics, sets: [MJD_PIN, ...DISPERSED], steps: 200 },
]);

let browser: Browser;
const tables = { node: [] as string[], chromium: [] as string[] };

beforeAll(async () => {
  const [esm, iife] = await Promise.all([bundle('esm'), bundle('iife')]);
  const dir = mkdtempSync(join(tmpdir(), 'osk-det-'));
  try {
    writeFileSync(join(dir, 'kernel.mjs'), esm);
    const { runCase } = (await import(pathToFileURL(join(dir, 'kernel.mjs')).href)) as { runCase: (c: Case) => string };
    tables.node = CASES.map(runCase);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  browser = await chromium.launch({ executablePath: CHROMIUM, args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'] });
  const page = await browser.newPage();
  const worker = `${iife}\nonmessage = (e) => postMessage(e.data.map((c) => osk.runCase(c)));`;
  tables.chromium = await page.evaluate(
    ([code, cases]) =>
      new Promise<string[]>((resolve, reject) => {
        const w = new Worker(URL.createObjectURL(new Blob([code], { type: 'text/javascript' })));
        w.onmessage = (e) => resolve(e.data as string[]);
        w.onerror = (e) => reject(new Error(e.message));
        w.postMessage(cases);
      }),
    [worker, CASES] as const,
  );
}, 120_000);

afterAll(async () => {
  await browser?.close();
});

describe('the same input gives the same table in Chromium (Web Worker) and in Node', () => {
  it.each(CASES.map((c, i) => [c.name, i] as const))('%s', (_name, i) => {
    const node = tables.node[i]!;
    const web = tables.chromium[i]!;
    expect(node.split('\n').length).toBeGreaterThan(300);
    const rows = node.split('\n');
    const webRows = web.split('\n');
    const first = rows.findIndex((r, k) => r !== webRows[k]);
    expect(first === -1 ? 'identical' : `row ${first}:\n${rows[first]}\n${webRows[first]}`).toBe('identical');
    expect(web).toBe(node);
  });
});
