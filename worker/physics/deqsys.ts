/**
 * OSK 3.7's ODE integrator (Java DEqSys + Engl45 + Norm): the Engeln-Müllges/Reutter
 * DGLSYS driver with England's embedded 4th/5th-order Runge-Kutta step and step-size control.
 *
 * It advances y' = f(x, y) from x to xEnd in place. The arithmetic follows the reference operation
 * by operation (including the buggy norm), so a model integrated with it reproduces OSK's numbers.
 * Work arrays are allocated once per integrator instance; an integration call allocates nothing.
 */
import type { SimLog } from '../kernel/log.js';
import * as det from './det-math.js';

/** y' = f(x, y): write the n derivatives into `f`. `y` must not be modified. */
export type DerivativeFn = (x: number, y: ArrayLike<number>, f: Float64Array) => void;

/** OSK's IFEHL return codes. */
export const DEQ_OK = 0;
/** Both tolerances below the numeric accuracy. */
export const DEQ_TOLERANCE_TOO_SMALL = 1;
/** The end point lies before the start point. */
export const DEQ_END_BEFORE_START = 2;
/** Initial step below the numeric accuracy (also: the step size collapsed, see `integrate`). */
export const DEQ_STEP_TOO_SMALL = 3;
/** Number of equations outside 1..MAX_EQUATIONS. */
export const DEQ_BAD_DIMENSION = 4;
/** More derivative calls than allowed; y holds the last accepted sub-step (a partial integration). */
export const DEQ_MAX_CALLS = 5;

/** DEqSys/Engl45 dimension their arrays for at most 20 equations. */
export const MAX_EQUATIONS = 20;

// OSK halves 1.0 until 1 + ε == 1 and doubles once more: exactly 2^-52 = Number.EPSILON.
const EPSILON = Number.EPSILON;
const EPS1 = det.pow(EPSILON, 0.75);
const EPS2 = 100.0 * EPSILON;

const ZEROS = new Float64Array(MAX_EQUATIONS);

/** max |aᵢ − bᵢ|: the norm Norm.NORM is documented as. */
export function maxAbsNorm(a: ArrayLike<number>, b: ArrayLike<number>, n: number): number {
  let max = 0.0;
  for (let i = 0; i < n; i++) {
    const d = Math.abs(a[i]! - b[i]!);
    if (d > max) max = d;
  }
  return max;
}

/** max |y4ᵢ − y5ᵢ| / (epsabs + epsrel·|y5ᵢ|): each component against its own tolerance (`corrected`). */
function scaledError(y4: ArrayLike<number>, y5: ArrayLike<number>, n: number, epsabs: number, epsrel: number): number {
  let max = 0.0;
  for (let i = 0; i < n; i++) {
    const d = Math.abs(y4[i]! - y5[i]!);
    const tol = epsabs + epsrel * Math.abs(y5[i]!);
    const r = tol > 0 ? d / tol : d > 0 ? Infinity : 0;
    if (r > max) max = r;
  }
  return max;
}

/**
 * `quirks.normIgnoresNegative` (Norm.NORM): documented as max|aᵢ − bᵢ|, but a negative difference is decremented
 * by 1 instead of negated, so it can never win: the result is the largest *positive* difference,
 * or 0. Step-size control therefore ignores components where the 4th-order value lies below the
 * 5th-order one, and the relative tolerance scales with the largest positive state value.
 */
export function oskNorm(a: ArrayLike<number>, b: ArrayLike<number>, n: number): number {
  let max = 0.0;
  for (let i = 0; i < n; i++) {
    const d = a[i]! - b[i]!;
    if (d > max) max = d;
  }
  return max;
}

export class DEqSys {
  private readonly k1 = new Float64Array(MAX_EQUATIONS);
  private readonly k2 = new Float64Array(MAX_EQUATIONS);
  private readonly k3 = new Float64Array(MAX_EQUATIONS);
  private readonly k4 = new Float64Array(MAX_EQUATIONS);
  private readonly k5 = new Float64Array(MAX_EQUATIONS);
  private readonly k6 = new Float64Array(MAX_EQUATIONS);
  private readonly yStage = new Float64Array(MAX_EQUATIONS);
  /** 4th- and 5th-order results of the last England step. */
  readonly y4 = new Float64Array(MAX_EQUATIONS);
  readonly y5 = new Float64Array(MAX_EQUATIONS);

  /**
   * @param n number of equations (OSK allows 1..20)
   * @param log where the DEqSys warnings and errors go
   * @param source model name the log lines are attributed to
   * @param oskErrorNorm OSK 3.7's step-size control (`quirks.normIgnoresNegative`): positive
   *   differences only, against one tolerance scaled by the largest positive state value. Else
   *   absolute differences, each component against epsabs + epsrel·|yᵢ|.
   */
  constructor(
    readonly n: number,
    private readonly log?: SimLog,
    private readonly source?: string,
    private readonly oskErrorNorm = true,
  ) {
    this.norm = oskErrorNorm ? oskNorm : maxAbsNorm;
  }

  private readonly norm: (a: ArrayLike<number>, b: ArrayLike<number>, n: number) => number;

  /**
   * Integrates y from x to xEnd, starting with step h; y is updated in place. Returns OSK's code:
   * DEQ_OK, or one of the DEQ_* errors (y is unchanged for 1–4; for 5 it holds a partial result).
   * `ifmax` bounds the derivative calls (6 per attempted step); it is only checked after an
   * accepted sub-step that did not reach xEnd.
   */
  integrate(
    deriv: DerivativeFn,
    x: number,
    y: number[] | Float64Array,
    xEnd: number,
    h: number,
    epsabs: number,
    epsrel: number,
    ifmax: number,
  ): number {
    const n = this.n;
    const sign = xEnd >= 0 ? 1.0 : -1.0;
    const xStop = (1.0 - sign * EPS2) * xEnd;
    let calls = 0;
    let last = false;

    const yMax = this.norm(y, ZEROS, n);
    if (epsabs <= EPS2 * yMax && epsrel <= EPS2) {
      return this.fail(DEQ_TOLERANCE_TOO_SMALL, 'Value for abs. and rel. accuracy in DEqSys() below numeric accuracy.');
    } else if (xStop < x) {
      return this.fail(DEQ_END_BEFORE_START, 'Integration step end not reached.');
    } else if (h < EPS2 * Math.abs(x)) {
      return this.fail(DEQ_STEP_TOO_SMALL, 'Value for integration stepsize in DEqSys() below numeric accuracy.');
    } else if (n <= 0 || n > MAX_EQUATIONS) {
      this.log?.error('Error in DEqSys() : Number of equations exceeds 20. ', this.source);
      this.log?.error('                    Dimension must also to be adapted in ENGL45() ', this.source);
      return DEQ_BAD_DIMENSION;
    }

    if (x + h > xStop) {
      h = xEnd - x;
      last = true;
    }
    for (;;) {
      this.englandStep(deriv, x, h, y);
      calls += 6;
      let s: number;
      if (this.oskErrorNorm) {
        const diff = oskNorm(this.y4, this.y5, n);
        if (diff < EPS2) {
          s = 2.0;
        } else {
          s = Math.sqrt((h * (epsabs + epsrel * oskNorm(this.y5, ZEROS, n))) / diff);
          s = Math.sqrt(s);
        }
      } else {
        const ratio = scaledError(this.y4, this.y5, n, epsabs, epsrel);
        s = ratio < EPS2 ? 2.0 : Math.sqrt(Math.sqrt(h / ratio));
      }
      if (s > 1.0) {
        // OSK accepts the 5th-order solution.
        for (let i = 0; i < n; i++) y[i] = this.y5[i]!;
        x = x + h;
        if (last) return DEQ_OK;
        if (calls > ifmax) {
          return this.fail(DEQ_MAX_CALLS, 'Max. number of integration function calls exceeded in DEqSys().', true);
        }
        h = 2.0 < 0.98 * s ? h * 2.0 : h * 0.98 * s;
        if (x + h >= xStop) {
          h = xEnd - x;
          last = true;
          if (h < EPS1 * Math.abs(xEnd)) return DEQ_OK;
        }
      } else {
        h = 0.5 > 0.98 * s ? h * 0.5 : h * 0.98 * s;
        last = false;
        // Not in OSK, which loops forever here: once the step no longer moves x, give up.
        if (x + h === x) {
          return this.fail(DEQ_STEP_TOO_SMALL, 'Value for integration stepsize in DEqSys() below numeric accuracy.');
        }
      }
    }
  }

  /** England's embedded formula (Engl45): y4 and y5 at x + h from y at x. */
  private englandStep(deriv: DerivativeFn, x: number, h: number, y: ArrayLike<number>): void {
    const { k1, k2, k3, k4, k5, k6, yStage: ys, y4, y5 } = this;
    const n = this.n;
    deriv(x, y, k1);
    for (let i = 0; i < n; i++) ys[i] = y[i]! + 0.5 * h * k1[i]!;
    deriv(x + 0.5 * h, ys, k2);
    for (let i = 0; i < n; i++) ys[i] = y[i]! + 0.25 * h * (k1[i]! + k2[i]!);
    deriv(x + 0.5 * h, ys, k3);
    for (let i = 0; i < n; i++) ys[i] = y[i]! + h * (-k2[i]! + 2.0 * k3[i]!);
    deriv(x + h, ys, k4);
    for (let i = 0; i < n; i++) ys[i] = y[i]! + (h / 27.0) * (7.0 * k1[i]! + 10.0 * k2[i]! + k4[i]!);
    deriv(x + (2.0 / 3.0) * h, ys, k5);
    for (let i = 0; i < n; i++) {
      ys[i] = y[i]! + 0.0016 * h * (28.0 * k1[i]! - 125.0 * k2[i]! + 546.0 * k3[i]! + 54.0 * k4[i]! - 378.0 * k5[i]!);
    }
    deriv(x + 0.2 * h, ys, k6);
    for (let i = 0; i < n; i++) {
      y4[i] = y[i]! + (h / 6.0) * (k1[i]! + 4.0 * k3[i]! + k4[i]!);
      y5[i] = y[i]! + (h / 336.0) * (14.0 * k1[i]! + 35.0 * k4[i]! + 162.0 * k5[i]! + 125.0 * k6[i]!);
    }
  }

  private fail(code: number, text: string, error = false): number {
    if (error) this.log?.error(text, this.source);
    else this.log?.warn(text, this.source);
    return code;
  }
}
