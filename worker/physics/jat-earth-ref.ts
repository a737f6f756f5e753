/**
 * JAT's (Java Astrodynamics Toolkit, as shipped in OSK 3.7's osk-j-jat-minimal.jar) clock and
 * Earth orientation: jat.spacetime.Time and EarthRef.eci2ecef, i.e. Montenbruck & Gill's chain
 * E = Pole · GHA(GAST) · Nutation(IAU 1980) · Precession(IAU 1976, J2000 → date).
 * Written from the jar's algorithm and constants, with the floating-point operations in JAT's order.
 */
import { zeroMat3, type Mat3 } from './mat3.js';
import * as det from './det-math.js';

/** JAT's MathUtils.PI = Math.acos(-1). */
const PI = det.acos(-1);
const DEG2RAD = PI / 180.0;
const ARCSEC2RAD = PI / 648000.0;
const PI2 = 2.0 * PI;
export const MJD_J2000 = 51544.5;
const SECONDS_PER_DAY = 86400.0;
/** JAT's Time.sec2days (the update multiplies by it rather than dividing by 86400). */
const SEC_TO_DAYS = 1.1574074074074073e-5;
const TT_MINUS_TAI = 32.184;
/** Arcseconds per revolution. */
const REV = 1296000.0;

export function frac(x: number): number {
  return x - Math.floor(x);
}

/** JAT's MathUtils.Modulo: y·Frac(x/y). */
export function modulo(x: number, y: number): number {
  return y * frac(x / y);
}

/**
 * TAI − UTC [s] from JAT's leap-second table: MJD at which each value starts.
 * `quirks.leapSecondTable1999` (JAT): the table ends with 32 s from 1999-01-01 (MJD 51179), so
 * any later date gets TT − UTC = 64.184 s (66.184 s would be right in 2010). Before 1972 it returns 0.
 */
const JAT_LEAP_SECONDS: readonly (readonly [number, number])[] = [
  [51179, 32], [50630, 31], [50083, 30], [49534, 29], [49169, 28], [48804, 27], [48257, 26],
  [47892, 25], [47161, 24], [46247, 23], [45516, 22], [45151, 21], [44786, 20], [44239, 19],
  [43874, 18], [43509, 17], [43144, 16], [42778, 15], [42413, 14], [42048, 13], [41683, 12],
  [41499, 11], [41317, 10],
];

/** The IERS table up to today's 37 s (IERS Bulletin C: no leap second announced after 2017-01-01). */
const LEAP_SECONDS: readonly (readonly [number, number])[] = [
  [57754, 37], [57204, 36], [56109, 35], [54832, 34], [53736, 33], ...JAT_LEAP_SECONDS,
];

export function taiMinusUtc(mjdUtc: number, jatTable = true): number {
  for (const [start, seconds] of jatTable ? JAT_LEAP_SECONDS : LEAP_SECONDS) if (mjdUtc >= start) return seconds;
  return 0;
}

export function utcToTt(mjdUtc: number, jatTable = true): number {
  return mjdUtc + (taiMinusUtc(mjdUtc, jatTable) + TT_MINUS_TAI) / SECONDS_PER_DAY;
}

/**
 * jat.spacetime.Time: a start MJD (UTC) plus simulation seconds. Field names as in JAT (and in
 * the reference traces). UT1 = UTC + UT1_UTC (0); TDB is not computed (nothing in OSK uses it).
 */
export class JatTime {
  sim_time = 0;
  UT1_UTC = 0;
  // Initialised to numbers: a field declared without one starts as undefined, and V8 then keeps
  // it tagged, allocating a new heap number at every store (update() runs every step).
  MJD_UTC_START = 0;
  MJD_UTC = 0;
  MJD_TT = 0;
  MJD_UT1 = 0;

  /** `jatLeapTable`: JAT's table that ends in 1999 (OSK 3.7), else the full one. */
  constructor(
    mjdUtcStart: number,
    readonly jatLeapTable = true,
  ) {
    this.MJD_UTC_START = mjdUtcStart;
    this.MJD_UTC = mjdUtcStart;
    this.MJD_TT = utcToTt(mjdUtcStart, jatLeapTable);
    this.MJD_UT1 = this.MJD_UTC + this.UT1_UTC / SECONDS_PER_DAY;
  }

  update(simSeconds: number): void {
    this.sim_time = simSeconds;
    this.MJD_UTC = this.MJD_UTC_START + simSeconds * SEC_TO_DAYS;
    this.MJD_TT = utcToTt(this.MJD_UTC, this.jatLeapTable);
    this.MJD_UT1 = this.MJD_UTC + this.UT1_UTC / SECONDS_PER_DAY;
  }
}

/**
 * JAT's RotationMatrix(axis, angle) into `r`: the frame rotation about x (1), y (2) or z (3) by
 * the angle in det.IO[0], which the caller writes (so that no double crosses the call).
 */
function rotationInto(axis: 1 | 2 | 3, r: Mat3): Mat3 {
  const sc = det.IO;
  det.sincos(sc);
  const s = sc[0]!;
  const c = sc[1]!;
  const ms = -1.0 * s;
  const [r0, r1, r2] = r;
  if (axis === 1) {
    r0[0] = 1.0, r0[1] = 0, r0[2] = 0;
    r1[0] = 0, r1[1] = c, r1[2] = s;
    r2[0] = 0, r2[1] = ms, r2[2] = c;
  } else if (axis === 2) {
    r0[0] = c, r0[1] = 0, r0[2] = ms;
    r1[0] = 0, r1[1] = 1.0, r1[2] = 0;
    r2[0] = s, r2[1] = 0, r2[2] = c;
  } else {
    r0[0] = c, r0[1] = s, r0[2] = 0;
    r1[0] = ms, r1[1] = c, r1[2] = 0;
    r2[0] = 0, r2[1] = 0, r2[2] = 1.0;
  }
  return r;
}

/** JAT's Matrix.times into `r` (not `a` or `b`): each element summed from 0 in k order. */
function jatMatMulInto(a: Mat3, b: Mat3, r: Mat3): Mat3 {
  for (let j = 0; j < 3; j++) {
    for (let i = 0; i < 3; i++) {
      const ai = a[i]!;
      let s = 0.0;
      for (let k = 0; k < 3; k++) s += ai[k]! * b[k]![j]!;
      r[i]![j] = s;
    }
  }
  return r;
}

/** IAU 1980 nutation series, 106 terms: multipliers of l, l′, F, D, Ω, then dψ, dψ·T, dε, dε·T in 0.1 mas. */
const NUTATION_ROWS: readonly (readonly number[])[] = [
  [0, 0, 0, 0, 1, -1719960, -1742, 920250, 89],
  [0, 0, 0, 0, 2, 20620, 2, -8950, 5],
  [-2, 0, 2, 0, 1, 460, 0, -240, 0],
  [2, 0, -2, 0, 0, 110, 0, 0, 0],
  [-2, 0, 2, 0, 2, -30, 0, 10, 0],
  [1, -1, 0, -1, 0, -30, 0, 0, 0],
  [0, -2, 2, -2, 1, -20, 0, 10, 0],
  [2, 0, -2, 0, 1, 10, 0, 0, 0],
  [0, 0, 2, -2, 2, -131870, -16, 57360, -31],
  [0, 1, 0, 0, 0, 14260, -34, 540, -1],
  [0, 1, 2, -2, 2, -5170, 12, 2240, -6],
  [0, -1, 2, -2, 2, 2170, -5, -950, 3],
  [0, 0, 2, -2, 1, 1290, 1, -700, 0],
  [2, 0, 0, -2, 0, 480, 0, 10, 0],
  [0, 0, 2, -2, 0, -220, 0, 0, 0],
  [0, 2, 0, 0, 0, 170, -1, 0, 0],
  [0, 1, 0, 0, 1, -150, 0, 90, 0],
  [0, 2, 2, -2, 2, -160, 1, 70, 0],
  [0, -1, 0, 0, 1, -120, 0, 60, 0],
  [-2, 0, 0, 2, 1, -60, 0, 30, 0],
  [0, -1, 2, -2, 1, -50, 0, 30, 0],
  [2, 0, 0, -2, 1, 40, 0, -20, 0],
  [0, 1, 2, -2, 1, 40, 0, -20, 0],
  [1, 0, 0, -1, 0, -40, 0, 0, 0],
  [2, 1, 0, -2, 0, 10, 0, 0, 0],
  [0, 0, -2, 2, 1, 10, 0, 0, 0],
  [0, 1, -2, 2, 0, -10, 0, 0, 0],
  [0, 1, 0, 0, 2, 10, 0, 0, 0],
  [-1, 0, 0, 1, 1, 10, 0, 0, 0],
  [0, 1, 2, -2, 0, -10, 0, 0, 0],
  [0, 0, 2, 0, 2, -22740, -2, 9770, -5],
  [1, 0, 0, 0, 0, 7120, 1, -70, 0],
  [0, 0, 2, 0, 1, -3860, -4, 2000, 0],
  [1, 0, 2, 0, 2, -3010, 0, 1290, -1],
  [1, 0, 0, -2, 0, -1580, 0, -10, 0],
  [-1, 0, 2, 0, 2, 1230, 0, -530, 0],
  [0, 0, 0, 2, 0, 630, 0, -20, 0],
  [1, 0, 0, 0, 1, 630, 1, -330, 0],
  [-1, 0, 0, 0, 1, -580, -1, 320, 0],
  [-1, 0, 2, 2, 2, -590, 0, 260, 0],
  [1, 0, 2, 0, 1, -510, 0, 270, 0],
  [0, 0, 2, 2, 2, -380, 0, 160, 0],
  [2, 0, 0, 0, 0, 290, 0, -10, 0],
  [1, 0, 2, -2, 2, 290, 0, -120, 0],
  [2, 0, 2, 0, 2, -310, 0, 130, 0],
  [0, 0, 2, 0, 0, 260, 0, -10, 0],
  [-1, 0, 2, 0, 1, 210, 0, -100, 0],
  [-1, 0, 0, 2, 1, 160, 0, -80, 0],
  [1, 0, 0, -2, 1, -130, 0, 70, 0],
  [-1, 0, 2, 2, 1, -100, 0, 50, 0],
  [1, 1, 0, -2, 0, -70, 0, 0, 0],
  [0, 1, 2, 0, 2, 70, 0, -30, 0],
  [0, -1, 2, 0, 2, -70, 0, 30, 0],
  [1, 0, 2, 2, 2, -80, 0, 30, 0],
  [1, 0, 0, 2, 0, 60, 0, 0, 0],
  [2, 0, 2, -2, 2, 60, 0, -30, 0],
  [0, 0, 0, 2, 1, -60, 0, 30, 0],
  [0, 0, 2, 2, 1, -70, 0, 30, 0],
  [1, 0, 2, -2, 1, 60, 0, -30, 0],
  [0, 0, 0, -2, 1, -50, 0, 30, 0],
  [1, -1, 0, 0, 0, 50, 0, 0, 0],
  [2, 0, 2, 0, 1, -50, 0, 30, 0],
  [0, 1, 0, -2, 0, -40, 0, 0, 0],
  [1, 0, -2, 0, 0, 40, 0, 0, 0],
  [0, 0, 0, 1, 0, -40, 0, 0, 0],
  [1, 1, 0, 0, 0, -30, 0, 0, 0],
  [1, 0, 2, 0, 0, 30, 0, 0, 0],
  [1, -1, 2, 0, 2, -30, 0, 10, 0],
  [-1, -1, 2, 2, 2, -30, 0, 10, 0],
  [-2, 0, 0, 0, 1, -20, 0, 10, 0],
  [3, 0, 2, 0, 2, -30, 0, 10, 0],
  [0, -1, 2, 2, 2, -30, 0, 10, 0],
  [1, 1, 2, 0, 2, 20, 0, -10, 0],
  [-1, 0, 2, -2, 1, -20, 0, 10, 0],
  [2, 0, 0, 0, 1, 20, 0, -10, 0],
  [1, 0, 0, 0, 2, -20, 0, 10, 0],
  [3, 0, 0, 0, 0, 20, 0, 0, 0],
  [0, 0, 2, 1, 2, 20, 0, -10, 0],
  [-1, 0, 0, 0, 2, 10, 0, -10, 0],
  [1, 0, 0, -4, 0, -10, 0, 0, 0],
  [-2, 0, 2, 2, 2, 10, 0, -10, 0],
  [-1, 0, 2, 4, 2, -20, 0, 10, 0],
  [2, 0, 0, -4, 0, -10, 0, 0, 0],
  [1, 1, 2, -2, 2, 10, 0, -10, 0],
  [1, 0, 2, 2, 1, -10, 0, 10, 0],
  [-2, 0, 2, 4, 2, -10, 0, 10, 0],
  [-1, 0, 4, 0, 2, 10, 0, 0, 0],
  [1, -1, 0, -2, 0, 10, 0, 0, 0],
  [2, 0, 2, -2, 1, 10, 0, -10, 0],
  [2, 0, 2, 2, 2, -10, 0, 0, 0],
  [1, 0, 0, 2, 1, -10, 0, 0, 0],
  [0, 0, 4, -2, 2, 10, 0, 0, 0],
  [3, 0, 2, -2, 2, 10, 0, 0, 0],
  [1, 0, 2, -2, 0, -10, 0, 0, 0],
  [0, 1, 2, 0, 1, 10, 0, 0, 0],
  [-1, -1, 0, 2, 1, 10, 0, 0, 0],
  [0, 0, -2, 0, 1, -10, 0, 0, 0],
  [0, 0, 2, -1, 2, -10, 0, 0, 0],
  [0, 1, 0, 2, 0, -10, 0, 0, 0],
  [1, 0, -2, -2, 0, -10, 0, 0, 0],
  [0, -1, 2, 0, 1, -10, 0, 0, 0],
  [1, 1, 0, -2, 1, -10, 0, 0, 0],
  [1, 0, -2, 2, 0, -10, 0, 0, 0],
  [2, 0, 0, 2, 0, 10, 0, 0, 0],
  [0, 0, 2, 4, 2, -10, 0, 0, 0],
  [0, 1, 0, 1, 0, 10, 0, 0, 0],
];

const NUTATION_WIDTH = 9;
/** The series flat, for a loop without per-row array loads. */
const NUTATION_TERMS = Float64Array.from(NUTATION_ROWS.flat());

/** The times a JatEarthRef needs (a JatTime qualifies). */
export interface JatEpoch {
  readonly MJD_UT1: number;
  readonly MJD_TT: number;
}

/**
 * jat.spacetime.EarthRef without ephemerides. Field names as in JAT: dpsi, deps [rad] and Om
 * (the Moon's node, rad) are left from the last nutation evaluation, as the traces show them.
 * The matrices are written into buffers the object owns (a step allocates none); a returned
 * matrix is valid until the next call.
 */
export class JatEarthRef {
  use_moon = false;
  use_sun = false;
  dpsi = 0;
  deps = 0;
  Om = 0;
  x_pole = 0.0;
  y_pole = 0.0;
  /** The TT date of the last nutation evaluation (the nutation matrix and GAST share it). */
  private nutatedAt = NaN;
  private readonly rotA = zeroMat3();
  private readonly rotB = zeroMat3();
  private readonly rotC = zeroMat3();
  private readonly part = zeroMat3();
  private readonly prec = zeroMat3();
  private readonly nut = zeroMat3();
  private readonly pole = zeroMat3();
  private readonly tod = zeroMat3();
  private readonly poleGha = zeroMat3();
  private readonly ecef = zeroMat3();

  /** As JAT's constructor, which evaluates the matrix once for the given epoch. */
  constructor(epoch: JatEpoch) {
    this.eci2ecef(epoch);
  }

  meanObliquity(mjdTt: number): number {
    const t = (mjdTt - MJD_J2000) / 36525.0;
    return DEG2RAD * (23.43929111 - ((46.815 + (5.9e-4 - 0.001813 * t) * t) * t) / 3600.0);
  }

  precMatrix(mjdTt: number): Mat3 {
    const mjd1 = MJD_J2000;
    const arcs = 1.0 / ARCSEC2RAD;
    const t = (mjd1 - MJD_J2000) / 36525.0;
    const dt = (mjdTt - mjd1) / 36525.0;
    const zeta = ((2306.2181 + (1.39656 - 1.39e-4 * t) * t + ((0.30188 - 3.44e-4 * t) + 0.017998 * dt) * dt) * dt) / arcs;
    const z = zeta + (((0.7928 + 4.11e-4 * t) + 2.05e-4 * dt) * dt * dt) / arcs;
    const theta = ((2004.3109 - (0.8533 + 2.17e-4 * t) * t - ((0.42665 + 2.17e-4 * t) + 0.041833 * dt) * dt) * dt) / arcs;
    det.IO[0] = theta;
    const rTheta = rotationInto(2, this.rotB);
    det.IO[0] = -zeta;
    const inner = jatMatMulInto(rTheta, rotationInto(3, this.rotC), this.part);
    det.IO[0] = -z;
    return jatMatMulInto(rotationInto(3, this.rotA), inner, this.prec);
  }

  /** Sets dpsi, deps and Om for the epoch (IAU 1980 theory, IERS 1996 node). */
  nutAngles(mjdTt: number): void {
    if (mjdTt === this.nutatedAt) return;
    const t = (mjdTt - MJD_J2000) / 36525.0;
    const t2 = t * t;
    const t3 = t2 * t;
    const l = modulo(485866.733 + 1.717915922633e9 * t + 31.31 * t2 + 0.064 * t3, REV);
    const lp = modulo(1287099.804 + 1.29596581224e8 * t - 0.577 * t2 - 0.012 * t3, REV);
    const f = modulo(335778.877 + 1.739527263137e9 * t - 13.257 * t2 + 0.011 * t3, REV);
    const d = modulo(1072261.307 + 1.602961601328e9 * t - 6.891 * t2 + 0.019 * t3, REV);
    const om = modulo(450160.0 - 6962890.2665 * t + 7.4722 * t2 + 0.007702 * t3 - 5.939e-5 * t3 * t, REV);
    let deps = 0.0;
    let dpsi = 0.0;
    const c = NUTATION_TERMS;
    for (let i = 0; i < c.length; i += NUTATION_WIDTH) {
      const arg = (c[i]! * l + c[i + 1]! * lp + c[i + 2]! * f + c[i + 3]! * d + c[i + 4]! * om) * ARCSEC2RAD;
      det.IO[0] = arg;
      det.sincos(det.IO);
      dpsi += (c[i + 5]! + c[i + 6]! * t) * det.IO[0]!;
      deps += (c[i + 7]! + c[i + 8]! * t) * det.IO[1]!;
    }
    this.dpsi = 1.0e-5 * dpsi * ARCSEC2RAD;
    this.deps = 1.0e-5 * deps * ARCSEC2RAD;
    this.Om = om * ARCSEC2RAD;
    this.nutatedAt = mjdTt;
  }

  nutMatrix(mjdTt: number): Mat3 {
    const eps = this.meanObliquity(mjdTt);
    this.nutAngles(mjdTt);
    det.IO[0] = -this.dpsi;
    const rDpsi = rotationInto(3, this.rotB);
    det.IO[0] = eps;
    const inner = jatMatMulInto(rDpsi, rotationInto(1, this.rotC), this.part);
    det.IO[0] = -eps - this.deps;
    return jatMatMulInto(rotationInto(1, this.rotA), inner, this.nut);
  }

  /** Equation of the equinoxes [rad] with JAT's two Ω terms ("Astro Almanac 96 modified"). */
  eqnEquinox(mjdTt: number): number {
    this.nutAngles(mjdTt);
    return (
      this.dpsi * det.cos(this.meanObliquity(mjdTt)) +
      (0.002649 * det.sin(this.Om) + 6.3e-5 * det.sin(2.0 * this.Om)) * ARCSEC2RAD
    );
  }

  /** Greenwich mean sidereal time [rad], 0..2π. */
  gmst(mjdUt1: number): number {
    const mjd0 = Math.floor(mjdUt1);
    const ut1 = SECONDS_PER_DAY * (mjdUt1 - mjd0);
    const t0 = (mjd0 - MJD_J2000) / 36525.0;
    const t = (mjdUt1 - MJD_J2000) / 36525.0;
    const gmstSeconds = 24110.54841 + 8640184.812866 * t0 + 1.002737909350795 * ut1 + (0.093104 - 6.2e-6 * t) * t * t;
    let angle = PI2 * frac(gmstSeconds / SECONDS_PER_DAY);
    angle = modulo(angle, PI2);
    if (angle < 0) angle = angle + PI2;
    return angle;
  }

  gast(mjdUt1: number, mjdTt: number): number {
    return modulo(this.gmst(mjdUt1) + this.eqnEquinox(mjdTt), PI2);
  }

  poleMatrix(): Mat3 {
    det.IO[0] = -this.x_pole;
    const rx = rotationInto(2, this.rotA);
    det.IO[0] = -this.y_pole;
    return jatMatMulInto(rx, rotationInto(1, this.rotB), this.pole);
  }

  trueOfDate(mjdTt: number): Mat3 {
    const p = this.precMatrix(mjdTt);
    return jatMatMulInto(this.nutMatrix(mjdTt), p, this.tod);
  }

  /** The ECI (J2000) → ECEF matrix for the epoch (the object's own buffer). */
  eci2ecef(epoch: JatEpoch): Mat3 {
    const tod = this.trueOfDate(epoch.MJD_TT);
    det.IO[0] = this.gast(epoch.MJD_UT1, epoch.MJD_TT);
    const gha = rotationInto(3, this.rotC);
    return jatMatMulInto(jatMatMulInto(this.poleMatrix(), gha, this.poleGha), tod, this.ecef);
  }
}
