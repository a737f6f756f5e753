import { describe, expect, it } from 'vitest';
import { JGM3_GRV } from '../../worker/data/jgm3-grv.js';
import { OSKGravityModel, UNIX_EPOCH_MJD } from '../../worker/models/environment/osk-gravity-model.js';
import { parseGrv } from '../../worker/physics/grv-file.js';
import { JatEarthRef, JatTime, taiMinusUtc, utcToTt } from '../../worker/physics/jat-earth-ref.js';
import { JatGravityModel, jatNormFactor } from '../../worker/physics/jat-gravity.js';
import { loadTrace, traceArray, traceNumber, traceString, type TraceCase } from '../helpers/trace.js';
import type { ModelContext } from '../../worker/kernel/model.js';
import { testContext } from './propulsion-chain.js';

const rel = (a: number, b: number) => (a === b ? 0 : Math.abs(a - b) / Math.abs(b));
const maxRel = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.max(...Array.from(b, (bv, i) => (bv === 0 ? Math.abs(a[i]!) : rel(a[i]!, bv))));
/** 2-D trace arrays are written "[a b c] [d e f]". */
const traceMatrix = (text: string) => [...text.matchAll(/\[([^\]]*)\]/g)].map((m) => m[1]!.trim().split(' ').map(Number));

/** The JAT clock origin that reproduces the 2012 reference tables (reference README). */
const REFERENCE_ORIGIN_MJD = 56114.54898148148;
/** 2010-03-01T22:55:00Z, the mission start of every reference input. */
const START_UNIX_S = 1267484100;
const STEP_S = 2;

/** A context whose clock stands at the start of step k (mission time start + (k − 1)·2 s). */
function contextAtStep(k: number): ModelContext {
  const ctx = testContext();
  ctx.time.simulatedMissionTimeString = '2010-03-01T22:55:00.000+0000';
  ctx.time.stepSize = STEP_S * 1000;
  ctx.time.init();
  for (let i = 1; i < k; i++) ctx.time.update();
  return ctx;
}

function makeGravity(ctx = contextAtStep(1)): OSKGravityModel {
  const g = new OSKGravityModel('23_Environment', ctx);
  g.order = 8;
  g.degree = 8;
  g.timeOriginMJD = REFERENCE_ORIGIN_MJD;
  g.init();
  return g;
}

/** Runs step k's time step from the traced input: the structure's new position. */
function gravityStep(which: TraceCase, k: number): { g: OSKGravityModel; point: string } {
  const point = `step${k}`;
  const ctx = contextAtStep(k);
  expect(ctx.time.getSimulatedMissionTimeAsDouble()).toBe(START_UNIX_S + (k - 1) * STEP_S);
  const g = makeGravity(ctx);
  g.scPositionECI.splice(0, 3, ...traceArray(loadTrace(which), point, '23_Environment', 'scPositionECI'));
  expect(g.timeStep()).toBe(0);
  return { g, point };
}

describe('STK .grv reader and the shipped JGM3 file', () => {
  const jgm3 = parseGrv(JGM3_GRV);

  it('reads the JGM3 header and all 2553 coefficient lines (n = 2..70)', () => {
    expect(jgm3.degree).toBe(70);
    expect(jgm3.order).toBe(70);
    expect(jgm3.gm).toBe(3.986004415e14);
    expect(jgm3.refDistance).toBe(6378136.3);
    expect(jgm3.normalized).toBe(true);
    // Σ_{n=2}^{70} (n + 1) lines.
    expect(jgm3.coefficients.length).toBe(2553);
    expect(jgm3.coefficients[0]).toEqual({ n: 2, m: 0, c: -4.8416537488647e-4, s: 0 });
    expect(jgm3.coefficients.at(-1)).toEqual({ n: 70, m: 70, c: -6.430693336999e-10, s: -1.8619596177139e-10 });
  });

  it('accepts CRLF, tabs and blank-separated headers as JAT does, and rejects broken files', () => {
    const crlf = 'x\r\nDegree\t\t2\r\nOrder 2\r\nGm \t 10.5\r\nRefDistance\t7\r\nNormalized No\r\nBEGIN Coefficients\r\n 2  1   0.5  -0.25\r\n bad line\r\nEND Coefficients\r\n';
    expect(parseGrv(crlf)).toEqual({
      degree: 2,
      order: 2,
      gm: 10.5,
      refDistance: 7,
      normalized: false,
      coefficients: [{ n: 2, m: 1, c: 0.5, s: -0.25 }],
    });
    expect(() => parseGrv('Order 2\nBEGIN Coefficients\nEND Coefficients\n')).toThrow(/Degree/);
    expect(() => parseGrv('Degree 2\n')).toThrow(/BEGIN/);
    expect(() => parseGrv('Degree 2\nBEGIN\n 2 0 1.0 0.0\n')).toThrow(/END/);
    expect(() => parseGrv('Degree 2\nBEGIN\n 3 0 1.0 0.0\nEND\n')).toThrow(/exceeds Degree 2/);
  });

  it('de-normalises with N = √((2 − δ_m0)(2n+1)(n−m)!/(n+m)!) (hand values)', () => {
    expect(jatNormFactor(2, 0)).toBe(Math.sqrt(5));
    expect(rel(jatNormFactor(2, 2), Math.sqrt((2 * 5) / 24))).toBeLessThan(1e-15);
    expect(rel(jatNormFactor(3, 1), Math.sqrt((2 * 7 * 2) / 24))).toBeLessThan(1e-15);
    const field = new JatGravityModel(8, 8, jgm3);
    expect(field.CS[2]![0]).toBe(Math.sqrt(5) * -4.8416537488647e-4);
    // J2 = −C20 ≈ 1.08263e-3.
    expect(rel(-field.CS[2]![0]!, 1.08263e-3)).toBeLessThan(1e-5);
    // S(2,2) sits at [m−1][n] = [1][2].
    expect(field.CS[1]![2]).toBe(jatNormFactor(2, 2) * -1.400266397588e-6);
    expect(field.CS[0]![0]).toBe(1);
  });

  it('adds JAT\'s +1 to Gm and RefDistance (OSK 3.7 quirk), as the trace shows', () => {
    const t = loadTrace('engine-off-2012');
    const field = new JatGravityModel(8, 8, jgm3);
    expect(field.GM).toBe(traceNumber(t, 'step2', '23_Environment', 'gravityModel.GM'));
    expect(field.R_ref).toBe(traceNumber(t, 'step2', '23_Environment', 'gravityModel.R_ref'));
  });

  it('throws, naming the model and sizes, where JAT would exit or overrun its tables', () => {
    const g = new OSKGravityModel('23_Environment', testContext());
    g.order = 71;
    g.degree = 8;
    expect(() => g.init()).toThrow(/23_Environment.*degree 71, order 8.*70×70/);
    g.order = 70;
    expect(() => g.init()).toThrow(/23_Environment.*keeps degrees below 70/);
    g.order = 4;
    g.degree = 5;
    expect(() => g.init()).toThrow(/23_Environment.*order ≤ degree/);
  });
});

describe('JAT clock and Earth orientation', () => {
  it('uses JAT\'s leap-second table, which stops at 32 s in 1999 (OSK 3.7 quirk)', () => {
    expect(taiMinusUtc(41316.9)).toBe(0);
    expect(taiMinusUtc(41317)).toBe(10);
    expect(taiMinusUtc(51178.99)).toBe(31);
    expect(taiMinusUtc(55256)).toBe(32);
    expect(utcToTt(70000)).toBe(70000 + 64.184 / 86400);
  });

  it('maps mission time to MJD as the trace shows: origin + t·sec2days, TT = UTC + 64.184 s', () => {
    const t = loadTrace('engine-off-2012');
    for (const k of [2, 3, 10, 100, 731]) {
      const point = `step${k}`;
      const time = new JatTime(REFERENCE_ORIGIN_MJD);
      time.update(START_UNIX_S + (k - 1) * STEP_S);
      for (const f of ['MJD_UTC', 'MJD_TT', 'MJD_UT1', 'MJD_UTC_START', 'sim_time'] as const) {
        expect(time[f], `${point} ${f}`).toBe(traceNumber(t, point, '23_Environment', `convertedMissionTime.${f}`));
      }
    }
  });

  it('with the default origin (Unix epoch) MJD_UTC is the simulated date', () => {
    const time = new JatTime(UNIX_EPOCH_MJD);
    time.update(START_UNIX_S);
    // 2010-03-01T22:55:00Z = MJD 55256.954861…
    expect(rel(time.MJD_UTC, 55256 + (22 * 3600 + 55 * 60) / 86400)).toBeLessThan(1e-15);
  });

  it('gives an orthonormal ECI→ECEF matrix whose GAST is GMST plus the equation of the equinoxes', () => {
    const time = new JatTime(UNIX_EPOCH_MJD);
    time.update(START_UNIX_S);
    const ref = new JatEarthRef(time);
    const e = ref.eci2ecef(time);
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        const dot = e[i]![0]! * e[j]![0]! + e[i]![1]! * e[j]![1]! + e[i]![2]! * e[j]![2]!;
        expect(Math.abs(dot - (i === j ? 1 : 0))).toBeLessThan(1e-15);
      }
    }
    // IAU-1980 nutation in 2010: |Δψ| < 17.3″, |Δε| < 9.3″.
    expect(Math.abs(ref.dpsi)).toBeLessThan(17.3 / 206264.8);
    expect(Math.abs(ref.deps)).toBeLessThan(9.3 / 206264.8);
    // USNO's approximation GMST = 18.697374558 h + 24.06570982441908 h·(JD − 2451545.0).
    const jd = time.MJD_UT1 + 2400000.5;
    const hours = (18.697374558 + 24.06570982441908 * (jd - 2451545.0)) % 24;
    const expected = (hours / 24) * 2 * Math.PI;
    expect(Math.abs(ref.gmst(time.MJD_UT1) - expected)).toBeLessThan(2e-5);
    const eqn = ref.eqnEquinox(time.MJD_TT);
    expect(Math.abs(ref.gast(time.MJD_UT1, time.MJD_TT) - ref.gmst(time.MJD_UT1) - eqn)).toBeLessThan(1e-15);
    // Beyond Δψ·cos ε JAT adds 0.002649″·sin Ω + 0.000063″·sin 2Ω.
    const extra = Math.abs(eqn - ref.dpsi * Math.cos(ref.meanObliquity(time.MJD_TT)));
    expect(extra).toBeGreaterThan(0);
    expect(extra).toBeLessThan((0.002712 / 3600) * (Math.PI / 180));
  });
});

describe('OSKGravityModel against the Java traces', () => {
  it('returns 0 and leaves gravity at 0 while the position is still (0, 0, 0)', () => {
    const g = makeGravity();
    expect(g.timeStep()).toBe(0);
    expect(g.gravAcceleration).toEqual([0, 0, 0, 0]);
    expect(g.convertedMissionTime.sim_time).toBe(0);
  });

  for (const which of ['engine-off-2012', 'engine-on'] as const) {
    const steps = which === 'engine-on' ? [2, 3, 4, 5, 10, 50, 300] : [2, 3, 4, 5, 10, 100, 731];
    for (const k of steps) {
      it(`${which} step ${k}: gravAcceleration and the JAT internals`, () => {
        const t = loadTrace(which);
        const { g, point } = gravityStep(which, k);
        const env = '23_Environment';
        expect(maxRel(g.gravAcceleration, traceArray(t, point, env, 'gravAcceleration')), 'gravAcceleration').toBeLessThan(1e-13);
        expect(maxRel(g.gravityVector, traceArray(t, point, env, 'gravityVector.x')), 'gravityVector').toBeLessThan(1e-13);
        for (const f of ['Om', 'deps', 'dpsi'] as const) {
          expect(rel(g.earthReference[f], traceNumber(t, point, env, `earthReference.${f}`)), f).toBeLessThan(1e-13);
        }
        const e = traceMatrix(traceString(t, point, env, 'eci2ECEFMatrix.A'));
        for (let i = 0; i < 3; i++) expect(maxRel(g.eci2ECEFMatrix[i]!, e[i]!), `E row ${i}`).toBeLessThan(1e-12);
        const v = traceMatrix(traceString(t, point, env, 'gravityModel.V'));
        const w = traceMatrix(traceString(t, point, env, 'gravityModel.W'));
        for (let i = 0; i < 10; i++) {
          expect(maxRel(g.gravityModel!.V[i]!, v[i]!), `V row ${i}`).toBeLessThan(1e-12);
          expect(maxRel(g.gravityModel!.W[i]!, w[i]!), `W row ${i}`).toBeLessThan(1e-12);
        }
      });
    }
  }

  it('magnitude is GM/r² to within J2 (physics check at the step-2 position)', () => {
    const { g } = gravityStep('engine-off-2012', 2);
    const r = Math.hypot(...g.scPositionECI);
    const point = 3.986004415e14 / (r * r);
    expect(Math.abs(g.gravAcceleration[0]! / point - 1)).toBeLessThan(2e-3);
    // Points (nearly) at the centre: ĝ ≈ −r̂.
    const dot = g.scPositionECI.reduce((s, x, i) => s + (x / r) * g.gravAcceleration[i + 1]!, 0);
    expect(dot).toBeLessThan(-0.99999);
  });

  it('updates gravAcceleration in place (subscribers hold the same array) and init zeroes it in place', () => {
    const g = makeGravity();
    const shared = g.gravAcceleration;
    g.scPositionECI.splice(0, 3, 6978137, 10000, 20000);
    g.timeStep();
    expect(g.gravAcceleration).toBe(shared);
    expect(shared[0]).toBeGreaterThan(8);
    g.init();
    expect(g.gravAcceleration).toBe(shared);
    expect(shared).toEqual([0, 0, 0, 0]);
  });
});
