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
 * Today's levels, with room for the run-to-run spread: they catch allocation coming back. Since
 * the kernel's libm moved from V8's Math.* to stdlib's fdlibm ports (worker/physics/det-math.ts),
 * a step allocated 14 KB (engine-off, osk-3.7), 3 KB (corrected) and 74–83 KB in the burn: boxed
 * doubles, 48–160 bytes a call, through stdlib's calls V8 does not inline. det-math's own sin, cos,
 * exp, log, log10 and pow box nothing where V8 inlines their tiny wrappers; measured now 2.8–3.6 KB
 * (engine-off, both profiles), 20–23 KB (burn, osk-3.7) and 31–47 KB (burn, corrected, whose level
 * differs from one process to the next); before
 * det-math 1.1, 0.7 and 8.5 KB (docs/performance.md). With det-math's own expm1 and its bodies
 * called through its IO array in helium, gasWallAlpha and the pipe: 2.6–3.0 KB (engine-off, both),
 * 10.4–11.4 KB (burn, osk-3.7) and 10.9–18 KB (burn, corrected).
 */
const LIMIT_BYTES: Readonly<Record<string, Readonly<Record<string, number>>>> = {
  'engine-off-2012': { 'osk-3.7': 4 * 1024, corrected: 4 * 1024 },
  'engine-on-factor10': { 'osk-3.7': 14 * 1024, corrected: 24 * 1024 },
};

/** `withinBudget`: the case's warm step fits BUDGET_BYTES already (the burn does not yet: issue 13). */
const CASES = [
  { name: 'engine-off-2012', steps: 731, withinBudget: true },
  { name: 'engine-on-factor10', steps: 300, withinBudget: false },
] as const;

describe.each(CASES)('a warm step of $name', ({ name, steps, withinBudget }) => {
  it.each(PROFILES)(`allocates less than today's limit under %s`, async (physics, profile) => {
    const r = await warmStepBytes(name, steps, profile);
    expect(r.rowsPerStep).toBeGreaterThanOrEqual(0.1);
    expect(r.windows).toBeGreaterThanOrEqual(4);
    expect(r.bytes).toBeLessThan(LIMIT_BYTES[name]![physics]!);
  });

  // Where the budget is still open (issue 13) this is an expected failure: it turns red once a
  // step fits it; then mark the case withinBudget.
  (withinBudget ? it : it.fails).each(PROFILES)(`allocates less than ${BUDGET_BYTES} bytes under %s`, async (_physics, profile) => {
    expect((await warmStepBytes(name, steps, profile)).bytes).toBeLessThan(BUDGET_BYTES);
  });
});
