/**
 * The whole stage under `corrected`, from the fixtures' input files. Rows B1–B4 (the default
 * burn, tests/fixtures/engine-on, 600 s: ~1 s) and C1–C2 (tests/fixtures/engine-off-2012 for
 * 86 400 s, 43 200 steps: ~10 s on an idle 2-core machine, the slowest validation test).
 */
import { describe, expect, it } from 'vitest';
import { burnFigures, coastDayFigures } from './checks/system.js';

describe('the default burn (engine-on, 600 s)', () => {
  const f = burnFigures(600);
  it('B1 Tsiolkovsky: Δv from the thrust acceleration equals Σ Isp·g0·ln(m_before/m_after) within 0.5 %', () => {
    expect(f.dvThrust).toBeGreaterThan(100);
    expect(Math.abs(f.dvThrust / f.dvTsiolkovsky - 1)).toBeLessThan(5e-3);
  });
  it('B2 propellant leaving the tank = mass through the engine = mass lost by the structure, within 0.1 %', () => {
    expect(f.structureMass).toBeGreaterThan(100);
    expect(Math.abs(f.tankMass / f.engineMass - 1)).toBeLessThan(1e-3);
    expect(Math.abs(f.structureMass / f.engineMass - 1)).toBeLessThan(1e-3);
  });
  it('B3 the final orbit matches the hand calculation (Tsiolkovsky Δv then vis-viva): energy within 2 %', () => {
    expect(Math.abs(f.energyFinal / f.energyHand - 1)).toBeLessThan(0.02);
    expect(f.final.escape).toBe(f.hand.escape);
  });
  it('B4 no warnings', () => expect(f.warnings).toBe(0));
});

describe('engine-off coast for a day (engine-off-2012, 86 400 s)', () => {
  const f = coastDayFigures();
  it('C1 the Jacobi integral (energy in the rotating 8×8 field) constant within 1e-6: no thrust without propellant flow', () => expect(f.energyDrift).toBeLessThan(1e-6));
  it('C2 the altitude band of the last orbit equals the first within 1 km; no NaN, no warnings', () => {
    expect(Math.abs(f.lastOrbit.min - f.firstOrbit.min)).toBeLessThan(1000);
    expect(Math.abs(f.lastOrbit.max - f.firstOrbit.max)).toBeLessThan(1000);
    expect(f.nonFinite).toBe(0);
    expect(f.warnings).toEqual([]);
  });
});
