/**
 * Issue 13's allocation budget: a warm step of the reference stage should allocate less than
 * 2 KB in both physics profiles (no per-step matrices, arrays, closures, frames or strings beyond
 * the table row). Measured as heap growth over GC-free windows of steps (tests/helpers/alloc.ts),
 * not as a timing, so a loaded machine does not change the verdict: a change that brings per-step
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

/**
 * Each case's limit: issue 13's 2 KB budget, and below it for engine-off, which sits far inside
 * (0.5–0.7 KB a step in both profiles; the burn 1.4–1.85 KB, the spread being V8's inlining
 * decisions from one process to the next). History in docs/performance.md: 14 KB (engine-off) and
 * 74–83 KB (burn) when the kernel's libm became stdlib's fdlibm ports; 2.6–3.0 and 9.4–11 KB after
 * det-math's own functions; then no double crossing a call V8 may not inline.
 */
const CASES = [
  { name: 'engine-off-2012', steps: 731, limit: 1536 },
  { name: 'engine-on-factor10', steps: 300, limit: BUDGET_BYTES },
] as const;

describe.each(CASES)('a warm step of $name', ({ name, steps, limit }) => {
  it.each(PROFILES)(`allocates less than ${limit} bytes (the budget is ${BUDGET_BYTES}) under %s`, async (_physics, profile) => {
    const r = await warmStepBytes(name, steps, profile);
    expect(r.rowsPerStep).toBeGreaterThanOrEqual(0.1);
    expect(r.windows).toBeGreaterThanOrEqual(4);
    expect(r.bytes).toBeLessThan(limit);
  });
});
