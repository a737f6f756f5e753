/**
 * OSK's DEqSys/Engl45 integrator on ODEs with known solutions, its step-size control, the
 * IFMAX cut-off, the error codes and the Norm quirk.
 */
import { describe, expect, it } from 'vitest';
import { SimLog, type LogMessage } from '../../worker/kernel/log.js';
import {
  DEQ_BAD_DIMENSION,
  DEQ_END_BEFORE_START,
  DEQ_MAX_CALLS,
  DEQ_OK,
  DEQ_STEP_TOO_SMALL,
  DEQ_TOLERANCE_TOO_SMALL,
  DEqSys,
  oskNorm,
  type DerivativeFn,
} from '../../worker/physics/deqsys.js';

/** y' = s·5x⁴ (y = s·x⁵): England's 5th-order quadrature is exact for it, Simpson (4th) is not. */
function quartic(sign: number, counter: { calls: number }): DerivativeFn {
  return (x, _y, f) => {
    counter.calls++;
    f[0] = sign * 5 * x ** 4;
  };
}

/** y' = −y, y(0) = 1. */
const decay: DerivativeFn = (_x, y, f) => {
  f[0] = -y[0]!;
};

function logged(): { log: SimLog; messages: LogMessage[] } {
  const log = new SimLog();
  const messages: LogMessage[] = [];
  log.addSink((m) => messages.push(m));
  return { log, messages };
}

describe('oskNorm (Norm.NORM)', () => {
  it('returns the largest positive difference and ignores negative ones (OSK 3.7 quirk)', () => {
    expect(oskNorm([1, 5, 2], [0, 1, 10], 3)).toBe(4);
    // |−8| would be the true maximum norm.
    expect(oskNorm([0, 0], [3, 8], 2)).toBe(0);
    expect(oskNorm([-7, -2], [0, 0], 2)).toBe(0);
    expect(oskNorm([1, 100], [0, 0], 1)).toBe(1);
  });
});

describe('DEqSys: one England step', () => {
  it('integrates y′ = 5x⁴ exactly with the 5th-order result, in 6 derivative calls', () => {
    const c = { calls: 0 };
    const dq = new DEqSys(1);
    const y = [0];
    expect(dq.integrate(quartic(1, c), 0, y, 1, 1, 1, 1, 4)).toBe(DEQ_OK);
    expect(y[0]).toBeCloseTo(1, 15);
    expect(c.calls).toBe(6);
    // The embedded 4th-order value is Simpson's rule: (0 + 4·5/16 + 5)/6.
    expect(dq.y4[0]).toBeCloseTo(6.25 / 6, 15);
  });

  it('shortens a step that overshoots the end to end exactly at xEnd', () => {
    const c = { calls: 0 };
    const y = [0];
    expect(new DEqSys(1).integrate(quartic(1, c), 0, y, 1, 5, 1, 1, 4)).toBe(DEQ_OK);
    expect(y[0]).toBeCloseTo(1, 15);
  });

  it('steps from epoch-second times as the tank does, with its tolerances (h = (t + 2) − t)', () => {
    const t0 = 1267484100;
    const c = { calls: 0 };
    const shifted: DerivativeFn = (x, y, f) => quartic(1, c)(x - t0, y, f);
    const y = [0];
    expect(new DEqSys(1).integrate(shifted, t0, y, t0 + 2, 2, 0.05, 0.05, 4)).toBe(DEQ_OK);
    expect(c.calls).toBe(6);
    // 2⁵, up to the rounding of the stage abscissae near 1.27e9 (ulp 2.4e-7).
    expect(y[0]! / 32 - 1).toBeCloseTo(0, 5);
  });

  it('has local errors of order 6 (5th-order result) and 5 (4th-order result)', () => {
    const dq = new DEqSys(1);
    const err = (h: number) => {
      const y = [1];
      dq.integrate(decay, 0, y, h, h, 1, 1, 4);
      return [Math.abs(y[0]! - Math.exp(-h)), Math.abs(dq.y4[0]! - Math.exp(-h))];
    };
    const [e5a, e4a] = err(0.2);
    const [e5b, e4b] = err(0.1);
    expect(Math.log2(e5a! / e5b!)).toBeCloseTo(6, 0);
    expect(Math.log2(e4a! / e4b!)).toBeCloseTo(5, 0);
  });
});

describe('DEqSys: step-size control', () => {
  it('accepts any step when the 4th-order value lies below the 5th (Norm quirk)', () => {
    // y′ = −5x⁴: y4 − y5 = −1/24 < 0, so the error estimate is 0 and S = 2 despite tiny tolerances.
    const c = { calls: 0 };
    const y = [0];
    expect(new DEqSys(1).integrate(quartic(-1, c), 0, y, 1, 1, 1e-12, 1e-12, 4)).toBe(DEQ_OK);
    expect(c.calls).toBe(6);
    expect(y[0]).toBeCloseTo(-1, 15);
  });

  it('rejects, shrinks and then stops after the first accepted sub-step when IFMAX = 4', () => {
    const c = { calls: 0 };
    const { log, messages } = logged();
    const y = [0];
    const code = new DEqSys(1, log, 'T').integrate(quartic(1, c), 0, y, 1, 1, 1e-3, 1e-3, 4);
    expect(code).toBe(DEQ_MAX_CALLS);
    // By hand: h = 1 gives S = (1·(1e-3 + 1e-3·1)/(1/24))^¼ = 0.468, so h = 0.5; there
    // S = (0.5·(1e-3 + 1e-3·0.5⁵)/(0.5⁵/24))^¼ = 0.7933 rejects again, h = 0.98·S·0.5; that step
    // is accepted, and with 18 calls > IFMAX the call ends at x = h, y = h⁵ (exact for a quartic).
    const s2 = Math.sqrt(Math.sqrt((0.5 * (1e-3 + 1e-3 * 0.5 ** 5)) / (0.5 ** 5 / 24)));
    expect(c.calls).toBe(18);
    expect(y[0]).toBeCloseTo((0.98 * s2 * 0.5) ** 5, 15);
    expect(messages).toEqual([
      { level: 'error', text: 'Max. number of integration function calls exceeded in DEqSys().', source: 'T' },
    ]);
  });

  it('with enough calls, sub-steps to the end point', () => {
    const c = { calls: 0 };
    const y = [0];
    expect(new DEqSys(1).integrate(quartic(1, c), 0, y, 1, 1, 1e-3, 1e-3, 10000)).toBe(DEQ_OK);
    // Each sub-step is exact for a quartic integrand, so only rounding remains.
    expect(y[0]).toBeCloseTo(1, 14);
    expect(c.calls).toBeGreaterThan(12);
  });

  it('meets a tight tolerance on y′ = −y over [0, 5]', () => {
    const y = [1];
    expect(new DEqSys(1).integrate(decay, 0, y, 5, 0.5, 1e-10, 1e-10, 1e6)).toBe(DEQ_OK);
    expect(Math.abs(y[0]! - Math.exp(-5))).toBeLessThan(1e-9);
  });
});

describe('DEqSys: plausibility checks', () => {
  const log1 = logged();
  const cases: [string, number, () => number, string][] = [
    ['zero tolerances', DEQ_TOLERANCE_TOO_SMALL, () => new DEqSys(1, log1.log).integrate(decay, 0, [1], 1, 1, 0, 0, 4),
      'Value for abs. and rel. accuracy in DEqSys() below numeric accuracy.'],
    ['end before start', DEQ_END_BEFORE_START, () => new DEqSys(1, log1.log).integrate(decay, 2, [1], 1, 1, 1, 1, 4),
      'Integration step end not reached.'],
    ['step below accuracy', DEQ_STEP_TOO_SMALL, () => new DEqSys(1, log1.log).integrate(decay, 1e9, [1], 2e9, 1e-6, 1, 1, 4),
      'Value for integration stepsize in DEqSys() below numeric accuracy.'],
    ['21 equations', DEQ_BAD_DIMENSION, () => new DEqSys(21, log1.log).integrate(decay, 0, [1], 1, 1, 1, 1, 4),
      'Error in DEqSys() : Number of equations exceeds 20. '],
  ];
  for (const [what, code, run, text] of cases) {
    it(`returns ${code} for ${what} and logs OSK's message`, () => {
      log1.messages.length = 0;
      expect(run()).toBe(code);
      expect(log1.messages[0]!.text).toBe(text);
    });
  }

  it('leaves y untouched when it refuses', () => {
    const y = [3, 4];
    new DEqSys(2).integrate(decay, 0, y, 1, 1, 0, 0, 4);
    expect(y).toEqual([3, 4]);
  });
});
