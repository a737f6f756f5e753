/**
 * The engine under `corrected` against the manual's verification runs (§11.12.2) and the
 * literature figure it cites (Astris: vacuum Isp 310 s, 23 kN), and the gap to NASA CEA
 * (tests/validation/data/cea-n2o4-mmh.txt). Rows N1–N6. Cost: ~0.05 s.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { NOMINAL_FUEL, NOMINAL_OX, ceaGap, engineAt, throttling } from './checks/engine.js';
import { dataPath } from './reference/data.js';
import { SimLog, type LogMessage } from '../../worker/kernel/log.js';
import { OF_FIT_RANGE } from '../../worker/models/rocketpropulsion/engine.js';

const rel = (a: number, b: number) => Math.abs(a / b - 1);

describe('manual §11.12.2.1: c* during throttling', () => {
  it('N1 constant O/F throttling (100 % → 10 %) keeps c* constant and thrust ∝ flow', () => {
    const run = throttling(false);
    for (const p of run) {
      expect(rel(p.cstar, run[0]!.cstar)).toBeLessThan(1e-12);
      expect(rel(p.thrust / p.level, run[0]!.thrust)).toBeLessThan(1e-3);
    }
  });
  it('N2 fuel-only throttling makes c* fall monotonically from its value at the nominal O/F', () => {
    const run = throttling(true);
    for (let i = 1; i < run.length; i++) expect(run[i]!.cstar).toBeLessThan(run[i - 1]!.cstar);
    expect(run[run.length - 1]!.cstar).toBeLessThan(0.9 * run[0]!.cstar);
  });
  it('N2 while the fuel is throttled to 10 % (O/F up to 15) c* and the thrust stay positive', () => {
    for (const p of throttling(true)) {
      expect(p.cstar, `c* at ${p.level * 100} % fuel, O/F ${p.of.toFixed(2)}`).toBeGreaterThan(0);
      expect(p.thrust, `thrust at ${p.level * 100} % fuel`).toBeGreaterThan(0);
    }
  });
  it('N2 beyond the fits\' O/F range (0.5–4) c* keeps falling as a diluted mixture; one warning names the engine and OF', () => {
    const log = new SimLog('warn');
    const seen: LogMessage[] = [];
    log.addSink((m) => seen.push(m));
    const run = throttling(true, log);
    const edge = run.find((p) => p.of > OF_FIT_RANGE[1])!;
    const last = run[run.length - 1]!;
    // O/F 15.17 at 10 % fuel: c*(4)·√(5/16.17).
    expect(last.of).toBeCloseTo(15.17, 2);
    expect(rel(last.cstar, 1496.9 * Math.sqrt(5 / (1 + last.of)))).toBeLessThan(1e-4);
    expect(last.k).toBe(edge.k);
    expect(seen).toHaveLength(1);
    expect(seen[0]!.source).toBe('20_Engine');
    expect(seen[0]!.text).toMatch(/mixture ratio OF outside .*0\.5–4/);
  });
});

describe('manual §11.12.2.2: c_f with altitude (figures as printed, 1 %)', () => {
  it('N3 at 30 km: c_f 1.8, Isp 300 s, thrust 22 200 N', () => {
    const e = engineAt(NOMINAL_FUEL, NOMINAL_OX, 30e3);
    expect(rel(e.cf, 1.8)).toBeLessThan(0.01);
    expect(rel(e.isp, 300)).toBeLessThan(0.01);
    expect(rel(e.thrust, 22200)).toBeLessThan(0.01);
  });
  it('N4 at 100 km: c_f 1.875, Isp 311 s, thrust 23 000 N', () => {
    const e = engineAt(NOMINAL_FUEL, NOMINAL_OX, 100e3);
    expect(rel(e.cf, 1.875)).toBeLessThan(0.01);
    expect(rel(e.isp, 310.99)).toBeLessThan(0.01);
    expect(rel(e.thrust, 23000)).toBeLessThan(0.01);
  });
  it('N5 in vacuum (600 km) against the Astris figure: Isp 310 s and 23 kN within 1 %', () => {
    const e = engineAt(NOMINAL_FUEL, NOMINAL_OX, 600e3);
    expect(rel(e.isp, 310)).toBeLessThan(0.01);
    expect(rel(e.thrust, 23000)).toBeLessThan(0.01);
  });
});

describe('NASA CEA, N2O4(L)/MMH(L) at 17.5 bar, O/F 1.517, ε = 100 (reported gap)', () => {
  const g = ceaGap(readFileSync(dataPath('cea-n2o4-mmh.txt'), 'utf8'));
  it('N6 ideal c* and ideal vacuum Isp within 2 % of CEA (the gap is reported in docs/validation.md)', () => {
    expect(Math.abs(g.of - 1.5172)).toBeLessThan(1e-3);
    expect(Math.abs(g.cstarGap)).toBeLessThan(0.02);
    expect(Math.abs(g.ivacGap)).toBeLessThan(0.02);
  });
});
