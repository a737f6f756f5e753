/**
 * Physics profiles: the quirk table is complete (code = README), every quirk is a live switch,
 * and `corrected` is the default.
 */
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadSimulation, type Simulation } from '../worker/kernel/simulation.js';
import { SimLog } from '../worker/kernel/log.js';
import {
  CORRECTED_PROFILE,
  OSK37_PROFILE,
  PHYSICS_NAMES,
  QUIRK_NAMES,
  profileByName,
  withQuirks,
  type QuirkName,
  type SimulationProfile,
} from '../worker/kernel/profile.js';
import { SplitT1 } from '../worker/models/rocketpropulsion/split-t1.js';
import { TimeHandler } from '../worker/kernel/time-handler.js';
import type { FluidPort } from '../worker/kernel/ports.js';
import { createPort } from '../worker/kernel/ports.js';
import { FIXTURES, MJD_PIN, ROOT } from './helpers/cli.js';

function load(fixture: string, profile: SimulationProfile, sets: readonly string[] = []): Simulation {
  const file = join(FIXTURES, fixture, 'input.xml');
  return loadSimulation(readFileSync(file, 'utf8'), file, { profile, sets: [MJD_PIN, ...sets], log: new SimLog('error'), now: () => 0 });
}

/** The table and every variable of every instance after `steps` steps. */
function fingerprint(fixture: string, profile: SimulationProfile, steps: number, sets: readonly string[] = []): string[] {
  const sim = load(fixture, profile, sets);
  let table = '';
  sim.onTable((c) => (table += c));
  sim.start();
  for (let i = 0; i < steps; i++) sim.step();
  sim.finish();
  const out = [table];
  for (const name of sim.instances.names()) {
    const inst = sim.instances.get(name)!;
    for (const v of Object.keys(inst.variables)) out.push(`${name}.${v}=${JSON.stringify((inst.target as Record<string, unknown>)[v])}`);
  }
  return out;
}

interface FlipCase {
  /** Flip the quirk off in osk-3.7, or on in corrected (where another quirk hides it under osk-3.7). */
  readonly base: 'osk-3.7' | 'corrected';
  readonly fixture: string;
  readonly steps: number;
  readonly sets?: readonly string[];
}

const ENGINE_ON: FlipCase = { base: 'osk-3.7', fixture: 'engine-on', steps: 12 };
/** The tank integrator settings only matter once the XML's tolerance reaches it (`fixedAccuracy` off). */
const TIGHT: FlipCase = { base: 'corrected', fixture: 'engine-on', steps: 12, sets: ['SimKernel.relAccuracy=1e-9'] };

const FLIPS: Partial<Record<QuirkName, FlipCase>> = {
  fixedAccuracy: TIGHT,
  normIgnoresNegative: TIGHT,
  tankIntegratorFourCalls: TIGHT,
  firstRowAtUnixEpoch: { ...ENGINE_ON, steps: 1 },
  // logOutput end="250.0": past it only osk-3.7 writes rows.
  logOutputWindowIgnored: { ...ENGINE_ON, steps: 130 },
  // Ignition demand of 0.3 kg/s fuel: O/F 15 in the first step.
  engineFitsUnbounded: { ...ENGINE_ON, steps: 2, sets: ['20_Engine.ingnitionFuelFlow=0.3'] },
  engineOffPlaceholderThrust: { base: 'osk-3.7', fixture: 'engine-off-2012', steps: 3 },
  // The fit in question covers 11–25 km; the engine fires there at the first step.
  atmosphereStratosphere2256: { ...ENGINE_ON, steps: 1, sets: ['20_Engine.alt=20000'] },
  // The engine held at 80 %: the propellant runs out at ~470 s.
  tankDeliversWhenEmpty: { base: 'corrected', fixture: 'engine-on', steps: 240, sets: ['21_EngineController.controlRangeMin=0.8'] },
  // Bottles at 240 and 255 bar: the split factor runs past 1 at step 2.
  junctionSplitUnbounded: { ...ENGINE_ON, steps: 2, sets: ['00_HPBottle.ptotal=240', '01_HPBottle.ptotal=255'] },
  // Bottles at 40 bar fall below the regulators' 18.8 bar after ~40 s.
  regulatorAboveInletPressure: { ...ENGINE_ON, steps: 30, sets: ['00_HPBottle.ptotal=40', '01_HPBottle.ptotal=40'] },
  // Supply closed: both regulators deliver 8 bar, below the tank's 18 bar.
  tankBlowdownNeverEnabled: { ...ENGINE_ON, sets: ['12_PReg', '15_PReg'].flatMap((m) => [`${m}.pcoeff[0]=8`, `${m}.pcoeff[1]=0`, `${m}.pcoeff[2]=0`, `${m}.pcoeff[3]=0`]) },
};

/** Quirks no reference case reaches in a consistent state: shown on the model itself. */
const UNIT_FLIPS: Partial<Record<QuirkName, () => void>> = {
  splitNaNAtZeroDemand: () => {
    const split = (profile: SimulationProfile) => {
      const m = new SplitT1('s', { time: new TimeHandler(), log: new SimLog('error'), epsrel: 0.05, epsabs: 0.05, quirks: profile.quirks, models: [] });
      for (const p of ['inputPort', 'outputPortLeft', 'outputPortRight']) (m as unknown as Record<string, FluidPort>)[p] = createPort('PureGasPort', p) as FluidPort;
      m.backIterStep();
      m.inputPort.setOutput('Helium', 6e6, 300, 0.02);
      m.iterationStep();
      return [m.mfoutLeft, m.mfoutRight];
    };
    expect(split(OSK37_PROFILE)).toEqual([NaN, NaN]);
    expect(split(withQuirks(OSK37_PROFILE, { splitNaNAtZeroDemand: false }))).toEqual([0.01, 0.01]);
  },
  gravityOrderAsDegree: () => {
    // degree 8, order 4: corrected evaluates that field; OSK 3.7 asks JAT for degree 4, order 8.
    const sets = ['23_Environment.degree=8', '23_Environment.order=4'];
    const g = load('engine-on', CORRECTED_PROFILE, sets).instances.get('23_Environment')!.target as { gravityModel: { n_desired: number; m_desired: number } };
    expect([g.gravityModel.n_desired, g.gravityModel.m_desired]).toEqual([8, 4]);
    expect(() => load('engine-on', withQuirks(CORRECTED_PROFILE, { gravityOrderAsDegree: true }), sets)).toThrow(/degree 4, order 8/);
  },
};

describe('physics profiles', () => {
  it('are found by name; an unknown name is a clear error', () => {
    expect(PHYSICS_NAMES).toEqual(['osk-3.7', 'corrected']);
    expect(profileByName('osk-3.7')).toBe(OSK37_PROFILE);
    expect(profileByName('corrected')).toBe(CORRECTED_PROFILE);
    expect(() => profileByName('java')).toThrow('unknown physics profile "java" (known: osk-3.7, corrected)');
    expect(QUIRK_NAMES.every((q) => OSK37_PROFILE.quirks[q] && !CORRECTED_PROFILE.quirks[q])).toBe(true);
  });

  it('default to corrected, and the table says which one ran', () => {
    const file = join(FIXTURES, 'engine-on', 'input.xml');
    const sim = loadSimulation(readFileSync(file, 'utf8'), file, { log: new SimLog('error') });
    expect(sim.profile).toBe(CORRECTED_PROFILE);
    let table = '';
    sim.onTable((c) => (table += c));
    sim.start();
    expect(table.split('\n')[0]).toMatch(/^OpenSimKit output file created by .*, physics corrected$/);
    // The first row carries the mission start time, not 1970.
    expect(table.split('\n')[8]).toMatch(/^2010-03-01T22:55:00\.000\t/);
  });

  it("logOutput's window cuts the table, not the telemetry: frames go on past its end", () => {
    const sim = load('engine-on', CORRECTED_PROFILE);
    let table = '';
    sim.onTable((c) => (table += c));
    const frames: number[] = [];
    sim.onFrame((f) => frames.push(f.timeMs));
    sim.start();
    for (let i = 0; i < 150; i++) sim.step();
    sim.finish();
    const start = Date.parse('2010-03-01T22:55:00.000Z');
    const rows = table.split('\n').filter((l) => /^\d{4}-/.test(l)).map((l) => (Date.parse(`${l.slice(0, 23)}Z`) - start) / 1000);
    // logOutput start="0.0" end="250.0" factor="1": one row per step up to 250 s.
    expect([rows[0], rows[rows.length - 1], rows.length]).toEqual([0, 250, 126]);
    expect([frames.length, (frames[frames.length - 1]! - start) / 1000]).toEqual([151, 300]);
  });

  it('the bundled inputs in work/ log the whole run (logOutput end 1e9 s)', () => {
    for (const f of readdirSync(join(ROOT, 'work')).filter((n) => n.endsWith('.xml'))) {
      expect(readFileSync(join(ROOT, 'work', f), 'utf8'), f).toMatch(/<logOutput start="0\.0" end="1\.0E9"/);
    }
  });

  it('the README table lists exactly the quirk switches', () => {
    const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
    const section = readme.slice(readme.indexOf('### OSK 3.7 behaviour'), readme.indexOf('Floating point:'));
    const rows = [...section.matchAll(/^\| `(\w+)` \|/gm)].map((m) => m[1]);
    expect(rows).toEqual([...QUIRK_NAMES]);
  });

  it('no model or kernel file keeps an unnamed OSK 3.7 quirk', () => {
    const files = (dir: string): string[] =>
      readdirSync(dir).flatMap((f) => (statSync(join(dir, f)).isDirectory() ? files(join(dir, f)) : f.endsWith('.ts') ? [join(dir, f)] : []));
    const marked = files(join(ROOT, 'worker')).filter((f) => readFileSync(f, 'utf8').includes('OSK 3.7 quirk'));
    expect(marked).toEqual([]);
  });
});

describe.each(QUIRK_NAMES.map((q) => [q]))('quirk %s', (quirk) => {
  it('changes some number when flipped alone', () => {
    const unit = UNIT_FLIPS[quirk];
    if (unit) return unit();
    const c = FLIPS[quirk] ?? ENGINE_ON;
    const base = c.base === 'osk-3.7' ? OSK37_PROFILE : CORRECTED_PROFILE;
    const flipped = withQuirks(base, { [quirk]: c.base === 'corrected' });
    const a = fingerprint(c.fixture, base, c.steps, c.sets);
    const b = fingerprint(c.fixture, flipped, c.steps, c.sets);
    expect(a.length).toBe(b.length);
    expect(b.filter((x, i) => x !== a[i]).length).toBeGreaterThan(0);
  });
});
