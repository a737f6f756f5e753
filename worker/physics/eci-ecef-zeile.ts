/**
 * The structure's own ECI→ECEF conversion (Java ScStructure.eci2ecef): O. Zeile's Simulink algorithm as
 * M. Fritz re-coded it for OSK 3.7 — GMST by a constant rotation rate, IAU-76 precession and a
 * one-term nutation. Operations are kept in the Java order so results match bit for bit.
 */

import { zeroMat3, type Mat3 } from './mat3.js';
import * as det from './det-math.js';

/** GMST of the x-axis of J2000 at the J2000 epoch [rad]. */
const GMST_J2000 = 1.74476716333061;
/**
 * Earth rotation rate [rad/s], written 7.2921158553·Math.pow(10, -5) in Java. HotSpot's
 * Math.pow(10, -5) is exactly 1e-5 (V8's pow, like StrictMath, is one ulp low), so the
 * product is taken with the literal 1e-5.
 */
const OMEGA_EARTH = 7.2921158553 * 1e-5;
const SECONDS_PER_DAY = 60 * 60 * 24;
/** TT − TAI [s], and OSK 3.7's typo of it (`quirks.ttMinusTaiTypo`). */
export const TT_MINUS_TAI = 32.184;
export const ZEILE_TT_MINUS_TAI = 32.194;
/** TAI − GPS [s]; the code adds it to the leap-second count to get TAI − UTC. */
export const TAI_MINUS_GPS = 19;
/** Zeile's degrees→radians π, truncated to 3.14159265 in OSK 3.7 (`quirks.truncatedPi`). */
export const ZEILE_PI = 3.14159265;

/** The rows·columns product exactly as Zeile's matrixmult writes it, into `r` (not `a` or `b`). */
function zeileMatMulInto(a: Mat3, b: Mat3, r: Mat3): Mat3 {
  for (let i = 0; i < 3; i++) {
    const ai = a[i]!;
    for (let j = 0; j < 3; j++) {
      r[i]![j] = ai[0]! * b[0]![j]! + ai[1]! * b[1]![j]! + ai[2]! * b[2]![j]!;
    }
  }
  return r;
}

function matVec(m: Mat3, v: ArrayLike<number>, out: number[]): void {
  for (let i = 0; i < 3; i++) {
    const mi = m[i]!;
    out[i] = mi[0]! * v[0]! + mi[1]! * v[1]! + mi[2]! * v[2]!;
  }
}

/** arcsec → rad with the truncated π, in the Java order `x/3600*3.14159265/180`. */
function arcsecToRad(x: number, pi: number): number {
  return ((x / 3600) * pi) / 180;
}

/** GMST [rad] for days since J2000.0 in UT1 (also what the app's 3D view turns the Earth by). */
export function zeileGmst(jd2000Ut1: number): number {
  // No modulo on GMST (both profiles): the trigonometric functions reduce the raw angle themselves;
  // it differs from a reduced one only in rounding (~1e-12 rad).
  return GMST_J2000 + OMEGA_EARTH * 86400 * (jd2000Ut1 + 0.5);
}

export interface ZeileTimes {
  /** Days since J2000.0 (noon) in UT1, the value OSK prints as "JD2000_UT1". */
  jd2000Ut1: number;
  /** Greenwich mean sidereal angle [rad], not reduced to 0..2π (OSK prints it as "GMST"). */
  gmst: number;
}

// The conversion's matrices and its result, rewritten by every call: a step allocates nothing.
const P = zeroMat3();
const N = zeroMat3();
const THETA = zeroMat3();
const THETA_N = zeroMat3();
const U = zeroMat3();
const THETA_DOT = zeroMat3();
const THETA_DOT_N = zeroMat3();
const U_DOT = zeroMat3();
const U_V = [0, 0, 0];
const U_DOT_R = [0, 0, 0];
const TIMES: ZeileTimes = { jd2000Ut1: 0, gmst: 0 };
const NO_OPTIONS: ZeileOptions = {};

export interface ZeileOptions {
  /** TT − TAI [s]; OSK 3.7 writes 32.194. */
  readonly ttMinusTai?: number;
  /** The π of the degree and arcsecond conversions; OSK 3.7 uses 3.14159265. */
  readonly pi?: number;
  /**
   * Turn the true equator of date by the apparent sidereal time GAST = GMST + Δψ·cos ε (the
   * equation of the equinoxes) instead of by GMST, which OSK 3.7 applies after its nutation
   * matrix (up to 17″ of Earth rotation, ~500 m at 7000 km).
   */
  readonly apparent?: boolean;
}

/**
 * Converts an ECI state to ECEF. `jd2000` is days since 2000-01-01T00:00 UTC, `ut1MinusUtc` in s,
 * `leapSeconds` the GPS−UTC leap count (OSK passes 0.0 and 15). Writes rEcef and vEcef.
 * Without options it is OSK 3.7's conversion. The returned times are valid until the next call.
 */
export function zeileEciToEcef(
  jd2000: number,
  ut1MinusUtc: number,
  leapSeconds: number,
  rEci: ArrayLike<number>,
  vEci: ArrayLike<number>,
  rEcef: number[],
  vEcef: number[],
  options: ZeileOptions = NO_OPTIONS,
): ZeileTimes {
  const { ttMinusTai = ZEILE_TT_MINUS_TAI, pi = ZEILE_PI, apparent = false } = options;
  const jd2000Ut1 = jd2000 + ut1MinusUtc / SECONDS_PER_DAY - 0.5;
  const jd2000Tt = jd2000 + (leapSeconds + ttMinusTai + TAI_MINUS_GPS) / SECONDS_PER_DAY - 0.5;

  // Precession (IAU 1976), angles in arcsec then rad.
  const t = jd2000Tt / 36525;
  const t2 = t * t; // pow(t, 2) and pow(t, 3) are fdlibm's exact t·t and t·t·t (det-math.ts)
  const t3 = t * t * t;
  let zeta = 2306.2181 * t + 0.30188 * t2 + 0.017998 * t3;
  let th = 2004.3109 * t - 0.42665 * t2 - 0.041833 * t3;
  let z = zeta + 0.7928 * t2 + 0.000205 * t3;
  zeta = arcsecToRad(zeta, pi);
  th = arcsecToRad(th, pi);
  z = arcsecToRad(z, pi);
  const sc = det.IO;
  sc[0] = z;
  det.sincos(sc);
  const sz = sc[0]!;
  const cz = sc[1]!;
  sc[0] = zeta;
  det.sincos(sc);
  const sZeta = sc[0]!;
  const cZeta = sc[1]!;
  sc[0] = th;
  det.sincos(sc);
  const st = sc[0]!;
  const ct = sc[1]!;
  const p = P;
  p[0]![0] = -sz * sZeta + cz * ct * cZeta;
  p[0]![1] = -sz * cZeta - cz * ct * sZeta;
  p[0]![2] = -cz * st;
  p[1]![0] = cz * sZeta + sz * ct * cZeta;
  p[1]![1] = cz * cZeta - sz * ct * sZeta;
  p[1]![2] = -sz * st;
  p[2]![0] = st * cZeta;
  p[2]![1] = -st * sZeta;
  p[2]![2] = ct;

  // One-term nutation driven by the Moon's ascending node.
  let om = 125 * 3600 + 2 * 60 + 40.28 - (1934 * 3600 + 8 * 60 + 10.539) * t + 7.455 * t2 + 0.008 * t3;
  om = arcsecToRad(om, pi);
  sc[0] = om;
  det.sincos(sc);
  const dp = ((-17.2 / 3600) * pi) / 180 * sc[0]!;
  const de = ((9.203 / 3600) * pi) / 180 * sc[1]!;
  const e = (23.43929111 * pi) / 180;
  sc[0] = e;
  det.sincos(sc);
  const se = sc[0]!;
  const ce = sc[1]!;
  sc[0] = e + de;
  det.sincos(sc);
  const sed = sc[0]!;
  const ced = sc[1]!;
  sc[0] = dp;
  det.sincos(sc);
  const sdp = sc[0]!;
  const cdp = sc[1]!;
  const n = N;
  n[0]![0] = cdp;
  n[0]![1] = -ce * sdp;
  n[0]![2] = -se * sdp;
  n[1]![0] = ced * sdp;
  n[1]![1] = ce * ced * cdp + se * sed;
  n[1]![2] = se * ced * cdp - ce * sed;
  n[2]![0] = sed * sdp;
  n[2]![1] = ce * sed * cdp - se * ced;
  n[2]![2] = se * sed * cdp + ce * ced;

  const gmst = zeileGmst(jd2000Ut1);
  const earthAngle = apparent ? gmst + dp * ce : gmst;
  sc[0] = earthAngle;
  det.sincos(sc);
  const sg = sc[0]!;
  const cg = sc[1]!;
  const theta = THETA;
  theta[0]![0] = cg;
  theta[0]![1] = sg;
  theta[0]![2] = 0;
  theta[1]![0] = -sg;
  theta[1]![1] = cg;
  theta[1]![2] = 0;
  theta[2]![0] = 0;
  theta[2]![1] = 0;
  theta[2]![2] = 1;

  const u = zeileMatMulInto(zeileMatMulInto(theta, n, THETA_N), p, U);
  const thetaDot = zeileMatMulInto(ROTATION_RATE_GENERATOR, theta, THETA_DOT);
  for (const row of thetaDot) for (let j = 0; j < 3; j++) row[j] = row[j]! * OMEGA_EARTH;
  const uDot = zeileMatMulInto(zeileMatMulInto(thetaDot, n, THETA_DOT_N), p, U_DOT);

  matVec(u, rEci, rEcef);
  matVec(u, vEci, U_V);
  matVec(uDot, rEci, U_DOT_R);
  for (let i = 0; i < 3; i++) vEcef[i] = U_V[i]! + U_DOT_R[i]!;
  TIMES.jd2000Ut1 = jd2000Ut1;
  TIMES.gmst = gmst;
  return TIMES;
}

/** d/dt of the Earth-rotation matrix is ω·MAT·Θ. */
const ROTATION_RATE_GENERATOR: Mat3 = [
  [0, 1, 0],
  [-1, 0, 0],
  [0, 0, 0],
];
