/**
 * JAT's spherical-harmonics gravity (jat.forces.GravityModel on SphericalHarmonicGravity, as in
 * OSK 3.7's jar): Montenbruck & Gill's V/W recursion with un-normalised coefficients, evaluated
 * in the Earth-fixed frame and rotated back to ECI. Operations follow JAT's order.
 */
import type { Mat3 } from './mat3.js';
import type { GrvFile } from './grv-file.js';

/**
 * MathUtils.factorial: n·(n−1)·…·1 by recursion, so the product runs upward from 1; a table of
 * the same products (n! overflows past 170).
 */
const FACTORIALS: readonly number[] = (() => {
  const f = [1.0, 1.0];
  for (let n = 2; n <= 170; n++) f.push(n * f[n - 1]!);
  return f;
})();

function factorial(n: number): number {
  return n < FACTORIALS.length ? FACTORIALS[n]! : Infinity;
}

/** JAT's de-normalisation factor √((2 − δ_m0)(2n + 1)(n − m)!/(n + m)!). */
export function jatNormFactor(n: number, m: number): number {
  const nmFact = factorial(n - m);
  const npmFact = factorial(n + m);
  const delta = m === 0 ? 1.0 : 0.0;
  const num = nmFact * (2.0 * n + 1.0) * (2.0 - delta);
  return Math.sqrt(num / npmFact);
}

/** `quirks.grvFileAddsOne` (JAT): readGrvFile adds 1.0 to the file's Gm and RefDistance values. */
export const JAT_GRV_OFFSET = 1.0;

function setIfInside(table: number[][], i: number, j: number, value: number): void {
  const row = table[i];
  if (row !== undefined && j < row.length) row[j] = value;
}

/**
 * The sizes JAT can evaluate. Beyond the file's Degree/Order JAT prints "desired size is greater
 * than max size from gravity file" and calls System.exit(-99); a degree equal to the file's
 * maximum or an order above the degree overruns its tables (ArrayIndexOutOfBounds). We throw.
 */
export function checkJatGravitySize(nDesired: number, mDesired: number, grv: GrvFile): void {
  const sizes = `degree ${nDesired}, order ${mDesired}`;
  if (nDesired > grv.degree || mDesired > grv.order) {
    throw new Error(`desired size (${sizes}) is greater than the gravity file's maximum (${grv.degree}×${grv.order})`);
  }
  if (!Number.isInteger(nDesired) || !Number.isInteger(mDesired) || mDesired < 0 || mDesired > nDesired) {
    throw new Error(`unusable gravity size (${sizes}): need 0 ≤ order ≤ degree`);
  }
  if (nDesired >= grv.degree || nDesired >= grv.order) {
    throw new Error(`gravity size (${sizes}) needs coefficients that JAT drops: it keeps degrees below ${Math.min(grv.degree, grv.order)}`);
  }
}

/**
 * The gravity field truncated at degree `nDesired` and order `mDesired` (JAT's n_desired and
 * m_desired). CS holds C(n,m) at [n][m] and S(n,m) at [m−1][n], as JAT stores them.
 */
export class JatGravityModel {
  readonly GM: number;
  readonly R_ref: number;
  readonly CS: number[][];
  /** Recursion tables, (n_desired + 2)², left with the last evaluation (traced by OSK). */
  readonly V: number[][];
  readonly W: number[][];
  private readonly rBodyFixed = [0, 0, 0];

  constructor(
    readonly n_desired: number,
    readonly m_desired: number,
    grv: GrvFile,
    jatOffset = true,
  ) {
    const offset = jatOffset ? JAT_GRV_OFFSET : 0.0;
    this.GM = grv.gm + offset;
    this.R_ref = grv.refDistance + offset;
    checkJatGravitySize(n_desired, m_desired, grv);
    // JAT reads into a (Degree+1)² table, then keeps only its first Degree rows and Order columns.
    this.CS = Array.from({ length: grv.degree }, () => Array.from({ length: grv.order }, () => 0));
    this.CS[0]![0] = 1.0;
    for (const k of grv.coefficients) {
      const f = grv.normalized ? jatNormFactor(k.n, k.m) : 1.0;
      setIfInside(this.CS, k.n, k.m, f * k.c);
      if (k.m > 0) setIfInside(this.CS, k.m - 1, k.n, f * k.s);
    }
    const dim = n_desired + 2;
    // Packed rows (not `new Array(dim).fill(0)`): V8 boxes every element read from a holey array.
    this.V = Array.from({ length: dim }, () => Array.from({ length: dim }, () => 0));
    this.W = Array.from({ length: dim }, () => Array.from({ length: dim }, () => 0));
  }

  /** Fills V and W for the Earth-fixed position E·r (M&G eq. 3.29–3.31). */
  private computeVW(r: ArrayLike<number>, e: Mat3): void {
    const rb = this.rBodyFixed;
    for (let i = 0; i < 3; i++) {
      const ei = e[i]!;
      let s = 0.0;
      for (let k = 0; k < 3; k++) s += ei[k]! * r[k]!;
      rb[i] = s;
    }
    const rSqr = 0.0 + rb[0]! * rb[0]! + rb[1]! * rb[1]! + rb[2]! * rb[2]!;
    const rRef = this.R_ref;
    const rho = (rRef * rRef) / rSqr;
    const x0 = (rRef * rb[0]!) / rSqr;
    const y0 = (rRef * rb[1]!) / rSqr;
    const z0 = (rRef * rb[2]!) / rSqr;
    const V = this.V;
    const W = this.W;
    const nMax = this.n_desired;
    let v = rRef / Math.sqrt(rSqr);
    V[0]![0] = v;
    W[0]![0] = 0.0;
    v = z0 * v;
    V[1]![0] = v;
    W[1]![0] = 0.0;
    for (let n = 2; n <= nMax + 1; n++) {
      v = ((2 * n - 1) * z0 * V[n - 1]![0]! - (n - 1) * rho * V[n - 2]![0]!) / n;
      V[n]![0] = v;
      W[n]![0] = 0.0;
    }
    for (let m = 1; m <= this.m_desired + 1; m++) {
      const vPrev = V[m - 1]![m - 1]!;
      const wPrev = W[m - 1]![m - 1]!;
      V[m]![m] = (2 * m - 1) * (x0 * vPrev - y0 * wPrev);
      W[m]![m] = (2 * m - 1) * (x0 * wPrev + y0 * vPrev);
      if (m <= nMax) {
        V[m + 1]![m] = (2 * m + 1) * z0 * V[m]![m]!;
        W[m + 1]![m] = (2 * m + 1) * z0 * W[m]![m]!;
      }
      for (let n = m + 2; n <= nMax + 1; n++) {
        V[n]![m] = ((2 * n - 1) * z0 * V[n - 1]![m]! - (n + m - 1) * rho * V[n - 2]![m]!) / (n - m);
        W[n]![m] = ((2 * n - 1) * z0 * W[n - 1]![m]! - (n + m - 1) * rho * W[n - 2]![m]!) / (n - m);
      }
    }
  }

  /** Acceleration [m/s²] in ECI at ECI position r, with e the ECI→ECEF matrix; into `out`. */
  gravity(r: ArrayLike<number>, e: Mat3, out: number[]): number[] {
    this.computeVW(r, e);
    const V = this.V;
    const W = this.W;
    const CS = this.CS;
    let ax = 0.0;
    let ay = 0.0;
    let az = 0.0;
    for (let m = 0; m <= this.m_desired; m++) {
      for (let n = m; n <= this.n_desired; n++) {
        const vn = V[n + 1]!;
        const wn = W[n + 1]!;
        if (m === 0) {
          const c = CS[n]![0]!;
          ax = ax - c * vn[1]!;
          ay = ay - c * wn[1]!;
          az = az - (n + 1) * c * vn[0]!;
        } else {
          const c = CS[n]![m]!;
          const s = CS[m - 1]![n]!;
          const fac = 0.5 * (n - m + 1) * (n - m + 2);
          ax = ax + (0.5 * (-c * vn[m + 1]! - s * wn[m + 1]!) + fac * (c * vn[m - 1]! + s * wn[m - 1]!));
          ay = ay + (0.5 * (-c * wn[m + 1]! + s * vn[m + 1]!) + fac * (-c * wn[m - 1]! + s * vn[m - 1]!));
          az = az + (n - m + 1) * (-c * vn[m]! - s * wn[m]!);
        }
      }
    }
    const scale = this.GM / (this.R_ref * this.R_ref);
    ax = ax * scale;
    ay = ay * scale;
    az = az * scale;
    // Back to ECI with the transpose, each component summed from 0 as JAT's Matrix.times does.
    for (let i = 0; i < 3; i++) out[i] = 0.0 + e[0]![i]! * ax + e[1]![i]! * ay + e[2]![i]! * az;
    return out;
  }
}
