/**
 * Issue 13's allocation budget: a warm step of the reference stage allocates less than 2 KB in
 * both physics profiles (no per-step matrices, arrays, closures, frames or strings beyond the
 * table row). Measured as heap growth over GC-free windows of steps (tests/helpers/alloc.ts), not
 * as a timing, so a loaded machine does not change the verdict: a change that brings per-step
 * allocation back fails here.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadSimulation } from '../worker/kernel/simulation.js';
import { SimLog } from '../worker/kernel/log.js';
import { CORRECTED_PROFILE, OSK37_PROFILE, withQuirks, type SimulationProfile } from '../worker/kernel/profile.js';
import { FIXTURES, MJD_PIN } from './helpers/cli.js';
import { allocationPerStep } from './helpers/alloc.js';

const BUDGET_BYTES = 2048;
/** Steps run before measuring: V8 has compiled the step's code by then. */
const WARMUP_STEPS = 3000;
const WINDOW = 40;
// corrected would stop writing rows after logOutput's window; its rows are part of the step.
const PROFILES = [OSK37_PROFILE, withQuirks(CORRECTED_PROFILE, { logOutputWindowIgnored: true })].map((p) => [p.name, p] as const);

/** Median bytes per warm step of a reference case; the rows its measured run wrote per step run. */
async function warmStepBytes(name: string, steps: number, profile: SimulationProfile): Promise<{ bytes: number; windows: number; rowsPerStep: number }> {
  const file = join(FIXTURES, name, 'input.xml');
  const xml = readFileSync(file, 'utf8');
  let rows = 0;
  const load = () => {
    const sim = loadSimulation(xml, file, { sets: [MJD_PIN], log: new SimLog('error'), profile });
    sim.onTable(() => rows++);
    sim.start();
    return sim;
  };
  for (let done = 0; done < WARMUP_STEPS; done += steps) {
    const sim = load();
    for (let i = 0; i < steps; i++) sim.step();
    sim.finish();
  }
  const sim = load();
  rows = 0;
  for (let i = 0; i < 20; i++) sim.step();
  const windows = Math.floor((steps - 20) / WINDOW);
  const r = await allocationPerStep(() => sim.step(), windows, WINDOW);
  const rowsPerStep = rows / (20 + windows * WINDOW);
  sim.finish();
  return { bytes: r.bytesPerStep, windows: r.windows, rowsPerStep };
}

describe('a warm step of engine-off-2012 (731 steps, every 10th row written)', () => {
  it.each(PROFILES)(`allocates less than ${BUDGET_BYTES} bytes under %s`, async (_physics, profile) => {
    const r = await warmStepBytes('engine-off-2012', 731, profile);
    expect(r.rowsPerStep).toBeGreaterThanOrEqual(0.1);
    expect(r.windows).toBeGreaterThanOrEqual(9);
    expect(r.bytes).toBeLessThan(BUDGET_BYTES);
  });
});

/**
 * Not within the budget yet (docs/performance.md): the engine's Newton loop, the gas lines and
 * the tank's sub-steps still box doubles. Before issue 13 a burn step allocated 31 KB under
 * osk-3.7 and 23–38 KB under corrected; these limits hold what was gained. Under corrected the
 * tank takes a varying number of sub-steps, and how much each boxes depends on what V8 inlined
 * in that process: 2–19 KB have been seen.
 */
const BURN_LIMIT_BYTES: Readonly<Record<string, number>> = { 'osk-3.7': 16 * 1024, corrected: 24 * 1024 };

describe('a warm step of engine-on-factor10 (300 steps of burn)', () => {
  it.each(PROFILES)('allocates less than before issue 13 under %s', async (physics, profile) => {
    const r = await warmStepBytes('engine-on-factor10', 300, profile);
    expect(r.rowsPerStep).toBeGreaterThanOrEqual(0.1);
    expect(r.windows).toBeGreaterThanOrEqual(4);
    expect(r.bytes).toBeLessThan(BURN_LIMIT_BYTES[physics]!);
  });
});
