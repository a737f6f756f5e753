/**
 * Tank blowdown mode (manual §11.8.4, never entered by the Java) under `corrected`, in the
 * engine-on burn. Rows T1–T5. Cost: ~5 s (six runs of the whole stage, 300–500 s).
 */
import { describe, expect, it } from 'vitest';
import { blowdownFigures, closedSupply, loadFixture } from './checks/system.js';
import type { TankT1 } from '../../worker/models/rocketpropulsion/tank-t1.js';

describe('supply closed: both regulator outlets fixed at 8 bar, below the tank pressure', () => {
  const f = blowdownFigures(closedSupply(8));
  it('T1 the tank enters blowdown at the first step and its fuel gas expands as a closed volume (> 50 %)', () => {
    expect(f.startTime).toBe(2);
    expect(f.expansion).toBeGreaterThan(1.5);
  });
  it('T1 while closed, fuel gas p and T stay between the isothermal and adiabatic expansion paths', () => {
    expect(f.pressureInside).toBe(true);
    expect(f.temperatureInside).toBe(true);
  });
  it('T2 while the blowdown flag is set the helium mass of the gas does not change (1e-9 per step)', () =>
    expect(f.heliumChangeInBlowdown).toBeLessThan(1e-9));
});

/** Both pressurant bottles filled to `bar` only. */
const bottlesAt = (bar: number) => [`00_HPBottle.ptotal=${bar}`, `01_HPBottle.ptotal=${bar}`];
/** The tank's regulated pressure [Pa] (12_PReg/15_PReg pcoeff[0]). */
const REGULATED = 18.8e5;

describe('supply running out: bottles at 40 bar instead of 280', () => {
  // A regulator cannot raise the pressure it is given: once the bottles have fallen to the set
  // point the supply closes and the tank must go to blowdown (OSK 3.7 kept "feeding" 18.8 bar
  // from emptied bottles until the helium state went NaN at step 54).
  const f = blowdownFigures(bottlesAt(40));
  it('T3 the bottles feed the regulated 18.8 bar until they have fallen to it (within 2 %), then the tank enters blowdown', () => {
    expect(f.startTime).toBeGreaterThan(20);
    expect(f.startTime).toBeLessThan(100);
    expect(Math.abs(f.supplyAtStart / REGULATED - 1)).toBeLessThan(0.02);
    expect(f.leftBlowdown).toBe(0);
  });
  it('T3 from then on the fuel gas expands as a closed volume, between the isothermal and adiabatic paths', () => {
    expect(f.expansion).toBeGreaterThan(1.5);
    expect(f.pressureInside).toBe(true);
    expect(f.temperatureInside).toBe(true);
  });
});

describe.each([2, 5])('bottles at %d bar, below the tank pressure', (bar) => {
  const f = blowdownFigures(bottlesAt(bar));
  it('T3 the tank is in blowdown from the first step and the 300 s run ends without NaN', () => {
    expect(f.startTime).toBe(2);
    expect(f.closedSteps).toBe(150);
    expect(f.pressureInside).toBe(true);
    expect(f.temperatureInside).toBe(true);
  });
});

describe('the engine held at 80 % until the propellant is gone (controlRangeMin 0.8, 500 s)', () => {
  const { sim, warnings } = loadFixture('engine-on', ['21_EngineController.controlRangeMin=0.8']);
  const tank = sim.system.models.find((m) => m.name === '17_Tank') as TankT1;
  for (let i = 0; i < 250; i++) sim.step();
  const y = tank.YK;
  it('T4 both compartments stop at their unusable residual (0.1 % of the load), the engine gives no thrust, no NaN', () => {
    expect(y[18]! / tank.MLOX).toBeCloseTo(0.001, 9);
    expect(y[19]! / tank.MLBR).toBeCloseTo(0.001, 9);
    expect(sim.read('20_Engine', 'thrust')).toBe(0);
    expect(warnings.map((w) => [w.source, w.text.replace(/ \(reported once.*/, '')])).toEqual([
      ['17_Tank', 'Tank: fuel exhausted down to the unusable residual; the outlet runs dry'],
      ['17_Tank', 'Tank: oxidizer exhausted down to the unusable residual; the outlet runs dry'],
    ]);
  });
});

describe('bottles at different pressures (240 and 255 bar) behind the junction', () => {
  const { sim, warnings } = loadFixture('engine-on', bottlesAt(240).slice(0, 1).concat(['01_HPBottle.ptotal=255']));
  const p = (b: string) => (sim.read(b, 'ptotal') as number) / 1e5;
  const early: number[] = [];
  let spread = 0;
  for (let i = 1; i <= 150; i++) {
    sim.step();
    if (i <= 5) early.push(sim.read('00_HPBottle', 'mftotal') as number);
    // While the burn draws helium (the controller shuts down at 200 s; then each bottle warms on its own).
    if (i >= 10 && i <= 95) spread = Math.max(spread, Math.abs(p('00_HPBottle') / p('01_HPBottle') - 1));
  }
  it('T5 the higher bottle feeds alone until the pressures meet, then they share the draw within 2 % of each other (a bottle cools as it delivers alone); no NaN, no warning', () => {
    expect(early).toEqual([0, 0, 0, 0, 0]);
    expect(spread).toBeLessThan(0.02);
    expect(p('00_HPBottle')).toBeLessThan(235);
    expect(warnings).toEqual([]);
  });
});
