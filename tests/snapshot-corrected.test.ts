/**
 * Snapshots under `corrected`: the private state only that profile uses (the structure's RK4 and
 * step-start mass, the tank's blowdown latch and dry outlet, the engine's and valves' clocks, the
 * warn-once counts) survives a save and a restore into a fresh simulation, so the restored run
 * writes the same rows and ends in the same state, byte for byte. Cost: ~2 s.
 */
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadSimulation, type Simulation } from '../worker/kernel/simulation.js';
import { SimLog } from '../worker/kernel/log.js';
import { CORRECTED_PROFILE } from '../worker/kernel/profile.js';
import { restoreSnapshot, saveSnapshot } from '../worker/control/snapshot.js';
import { FIXTURES, MJD_PIN, ROOT } from './helpers/cli.js';

const input = readFileSync(join(FIXTURES, 'engine-on', 'input.xml'), 'utf8');

function load(sets: readonly string[]): { sim: Simulation; rows: string[] } {
  const sim = loadSimulation(input, 'engine-on.xml', { sets: [MJD_PIN, ...sets], now: () => 0, profile: CORRECTED_PROFILE, log: new SimLog('error') });
  const rows: string[] = [];
  sim.onTable((c) => rows.push(c));
  return { sim, rows };
}

const dataRows = (chunks: readonly string[]) => chunks.join('').split('\n').filter((l) => /^\d{4}-\d\d-\d\dT/.test(l));

/** The state as the snapshot encodes it, without the run's own bookkeeping lines. */
const stateOf = (sim: Simulation) => {
  const doc = JSON.parse(saveSnapshot(sim)) as Record<string, unknown>;
  return JSON.stringify([doc['models'], doc['ports'], doc['timeHandler'], doc['log']]);
};

interface Case {
  readonly name: string;
  readonly sets: readonly string[];
  readonly saveAt: readonly number[];
  readonly total: number;
}

const CASES: Case[] = [
  // Bottles at 40 bar: blowdown from step 22; the controller shuts the engine down at 200 s (step 100).
  { name: 'mid-burn, after blowdown starts, after shutdown', sets: ['00_HPBottle.ptotal=40', '01_HPBottle.ptotal=40'], saveAt: [15, 30, 110], total: 130 },
  // Held at 80 %: the tank runs dry at step ~235 (its warn-once and dry outlet).
  { name: 'after the tank has run dry', sets: ['21_EngineController.controlRangeMin=0.8'], saveAt: [236], total: 245 },
];

describe.each(CASES)('corrected, saved $name', (c) => {
  const full = load(c.sets);
  full.sim.start();
  const tableAt: number[] = [];
  for (let i = 1; i <= c.total; i++) {
    full.sim.step();
    tableAt[i] = full.rows.length;
  }
  const fullState = stateOf(full.sim);
  it.each(c.saveAt.map((n) => [n]))('at step %i: a fresh simulation restored from it writes the same rows and ends in the same state', (n) => {
    const first = load(c.sets);
    first.sim.start();
    for (let i = 0; i < n; i++) first.sim.step();
    const text = saveSnapshot(first.sim);
    const fresh = load(c.sets);
    restoreSnapshot(fresh.sim, text, 'snap.json');
    fresh.sim.resume();
    for (let i = n; i < c.total; i++) fresh.sim.step();
    // The restored table starts with its own preamble; its rows are those the full run wrote after step n.
    const after = dataRows(full.rows.slice(tableAt[n]!));
    expect(dataRows(fresh.rows)).toEqual(after);
    if (n * 2 < 250) expect(after.length).toBeGreaterThan(0); // inside logOutput's 0–250 s
    expect(stateOf(fresh.sim)).toBe(fullState);
  });
});

describe('no model state can hide from the snapshot', () => {
  // The snapshot carries every own data field of every model and of what it reaches (snapshot.ts);
  // what it cannot see is state held elsewhere: #private fields, or module-level variables.
  const files = (dir: string): string[] =>
    readdirSync(dir).flatMap((f) => (statSync(join(dir, f)).isDirectory() ? files(join(dir, f)) : f.endsWith('.ts') ? [join(dir, f)] : []));
  /** Module-level `let`s that hold constant data built on first use, not state of a run. */
  const CONSTANT_CACHES = ['jgm3'];
  it('models keep no #private field and no module-level variable but constant caches', () => {
    const found: string[] = [];
    for (const f of files(join(ROOT, 'worker', 'models'))) {
      const src = readFileSync(f, 'utf8');
      for (const m of src.matchAll(/^\s+(?:static\s+)?#(\w+)/gm)) found.push(`${f}: #${m[1]}`);
      for (const m of src.matchAll(/^(?:export\s+)?(?:let|var)\s+(\w+)/gm)) if (!CONSTANT_CACHES.includes(m[1]!)) found.push(`${f}: ${m[1]}`);
    }
    expect(found).toEqual([]);
  });
});
