import { CORRECTED_QUIRKS, OSK37_QUIRKS } from '../../worker/kernel/profile.js';
import { describe, expect, it } from 'vitest';
import { SimLog } from '../../worker/kernel/log.js';
import { compressibilityFactor, helium, heliumState } from '../../worker/physics/helium.js';
import { JKC_INDEX_WARNING, jkcParam, jouleKelvinCoefficient } from '../../worker/physics/helium-jkc.js';
import { NUSSELT_EXPONENT, gasWallAlpha } from '../../worker/physics/gas-heat-transfer.js';
import { loadTrace, traceNumber } from '../helpers/trace.js';

const rel = (a: number, b: number) => Math.abs(a - b) / Math.abs(b);

describe('helium properties (Helium.HELIUM)', () => {
  it('compressibility at 300 K, 280 bar from the manual polynomial, worked by hand', () => {
    // FAKTOR(300) = 1.913688e-3 − 2.5562826e-3 + 1.2229605e-3 − 1.24074207e-4
    expect(rel(compressibilityFactor(300), 4.56291693e-4)).toBeLessThan(1e-12);
    // Z = 1 + FAKTOR·280
    expect(rel(helium(280e5, 300).z, 1.12776167404)).toBeLessThan(1e-12);
    // ideal gas at p = 0
    expect(helium(0, 300).z).toBe(1);
  });

  it('density is p/(R·T·Z) and the bottle mass at load is the Java value', () => {
    const he = helium(280e5, 300);
    expect(rel(he.rho, 280e5 / (2077 * 300 * 1.12776167404))).toBeLessThan(1e-11);
    const t = loadTrace('engine-on');
    const volume = traceNumber(t, 'load', '00_HPBottle', 'volume');
    expect(he.rho * volume).toBe(traceNumber(t, 'load', '00_HPBottle', 'mtotal'));
  });

  it('transport properties are those of helium near room temperature', () => {
    // Literature (1 bar, 300 K): η ≈ 1.99e-5 Pa·s, λ ≈ 0.155 W/(m·K).
    const he = helium(1e5, 300);
    expect(rel(he.eta, 1.99e-5)).toBeLessThan(0.03);
    expect(rel(he.lambda, 0.155)).toBeLessThan(0.05);
    expect(rel(he.nue, he.eta / he.rho)).toBe(0);
    // Viscosity grows with pressure and temperature.
    expect(helium(280e5, 300).eta).toBeGreaterThan(he.eta);
    expect(helium(1e5, 350).eta).toBeGreaterThan(he.eta);
  });

  it('reuses the out object, and its result while the state repeats', () => {
    const out = heliumState();
    expect(helium(60e5, 290, out)).toBe(out);
    const fresh = helium(60e5, 290);
    expect(out.eta).toBe(fresh.eta);
    expect(out.lambda).toBe(fresh.lambda);
    out.eta = -1;
    expect(helium(60e5, 290, out).eta).toBe(-1);
    expect(helium(60e5, 291, out).eta).toBe(helium(60e5, 291).eta);
  });

  it('shares the recent states between callers: each (p, T) gets its own properties, −0 and +0 apart', () => {
    // A few states asked in a shuffled order with repeats, by fresh objects: more states than the
    // shared memory holds, so some come from it and some are evaluated again.
    const states = [...Array(7).keys()].map((i) => [(20 + 37 * i) * 1e5, 120 + 23 * i] as const);
    const first = new Map<number, number[]>();
    let k = 1;
    for (let n = 0; n < 200; n++) {
      k = (k * 48271) % 2147483647;
      const i = k % states.length;
      const [p, t] = states[i]!;
      const he = helium(p, t);
      const props = [he.eta, he.nue, he.z, he.rho, he.lambda];
      if (!first.has(i)) first.set(i, props);
      expect(props).toEqual(first.get(i));
    }
    expect(new Set([...first.values()].map((v) => v[0])).size).toBe(states.length);
    expect(Object.is(helium(0, 300).rho, 0)).toBe(true);
    expect(Object.is(helium(-0, 300).rho, -0)).toBe(true);
    expect(Object.is(helium(0, 300).rho, 0)).toBe(true);
  });
});

describe('Joule-Kelvin coefficient (HeliumJKC)', () => {
  // Node polynomials at 300 K worked by hand from the table: Σ KOEFF[i][j]·300^i.
  const node2 = 0.0602747956; // 80 bar
  const node3 = 0.0603456483; // 120 bar

  it('at a table node it is minus the node polynomial', () => {
    expect(rel(jouleKelvinCoefficient(80, 300), -node2)).toBeLessThan(1e-9);
    expect(rel(jouleKelvinCoefficient(120, 300), -node3)).toBeLessThan(1e-9);
  });

  it('is linear in p between nodes', () => {
    expect(rel(jouleKelvinCoefficient(100, 300), -(node2 + 0.5 * (node3 - node2)))).toBeLessThan(1e-9);
  });

  it('above 320 bar extrapolates the 280-320 bar pair from a 320 bar base (OSK 3.7)', () => {
    const log = new SimLog();
    const p7 = -jouleKelvinCoefficient(280, 300, log);
    const at320 = -jouleKelvinCoefficient(320, 300, log);
    expect(at320).toBe(p7);
    const col8 = [0, 1, 2, 3, 4].reduce((s, i) => s + jkcParam(i, 8) * Math.pow(300, i), 0);
    expect(rel(-jouleKelvinCoefficient(340, 300, log), p7 + 0.5 * (col8 - p7))).toBeLessThan(1e-12);
    expect(log.repeatCount(JKC_INDEX_WARNING, 'HeliumJKC')).toBe(0);
  });

  it('warns on every use of node 0 (below 40 bar) and still returns the node-0 value', () => {
    const log = new SimLog();
    const seen: string[] = [];
    log.addSink((m) => seen.push(`${m.level}:${m.text}`));
    expect(jkcParam(0, 0, log)).toBe(2.423013e-2);
    expect(jkcParam(4, 9, log)).toBe(-1.854994e-12);
    expect(jkcParam(7, 3, log)).toBe(-1.785917e-12);
    expect(log.repeatCount(JKC_INDEX_WARNING, 'HeliumJKC')).toBe(3);
    jouleKelvinCoefficient(20, 300, log); // five node-0 coefficients
    expect(log.repeatCount(JKC_INDEX_WARNING, 'HeliumJKC')).toBe(8);
    expect(seen).toHaveLength(1);
    expect(seen[0]).toMatch(/^warn:Indices out of bounds in JKCParams/);
    jouleKelvinCoefficient(60, 300, log);
    expect(log.repeatCount(JKC_INDEX_WARNING, 'HeliumJKC')).toBe(8);
  });
});

describe('gas-wall heat transfer', () => {
  const he = helium(60e5, 300);
  it('uses the OSK 3.7 integer-division exponent: Nu = (Ξ/8)(Re−1000)·Pr·2', () => {
    expect(NUSSELT_EXPONENT).toBe(0);
    const re = 5e4;
    const xi = Math.pow(1.82 * Math.log10(re) - 1.64, -2);
    const pr = (5223.2 * he.eta) / he.lambda;
    const nu = (xi / 8) * (re - 1000) * pr * 2;
    expect(rel(gasWallAlpha(re, he, 0.014, 0.1, new SimLog(), undefined, OSK37_QUIRKS), (nu * he.lambda) / 0.014)).toBeLessThan(1e-14);
  });

  it('gives no heat transfer below Re 2300 and clamps above 2e6 with an INFO log', () => {
    const log = new SimLog();
    const seen: string[] = [];
    log.addSink((m) => seen.push(m.text));
    expect(gasWallAlpha(2299, he, 0.014, 0.1, log, undefined, OSK37_QUIRKS)).toBe(0);
    expect(gasWallAlpha(5e6, he, 0.014, 0.1, log, 'X', OSK37_QUIRKS)).toBe(gasWallAlpha(2e6, he, 0.014, 0.1, new SimLog(), undefined, OSK37_QUIRKS));
    expect(seen).toEqual(['Re number exceeding upper limit']);
  });

  it('under corrected physics uses the 2/3 exponent and a laminar Nusselt number (≥ 3.66) below Re 2300', () => {
    const re = 5e4;
    const xi = Math.pow(1.82 * Math.log10(re) - 1.64, -2);
    const pr = (5223.2 * he.eta) / he.lambda;
    const nu = ((xi / 8) * (re - 1000) * pr) / (1 + 12.7 * Math.sqrt(xi / 8) * (Math.pow(pr, 2 / 3) - 1)) * (1 + Math.pow(0.014 / 0.1, 2 / 3));
    expect(rel(gasWallAlpha(re, he, 0.014, 0.1, new SimLog(), undefined, CORRECTED_QUIRKS), (nu * he.lambda) / 0.014)).toBeLessThan(1e-14);
    const still = gasWallAlpha(0, he, 0.014, 0.1, new SimLog(), undefined, CORRECTED_QUIRKS);
    expect(still).toBeCloseTo((3.66 * he.lambda) / 0.014, 12);
    expect(gasWallAlpha(2299, he, 0.014, 0.1, new SimLog(), undefined, CORRECTED_QUIRKS)).toBeGreaterThan(still);
  });
});
