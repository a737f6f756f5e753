/**
 * The transcendental functions the kernel uses, the same bit for bit on every JavaScript engine.
 * ECMAScript leaves Math.sin, cos, exp, log, pow… implementation-defined, and they do differ:
 * between Node 20's V8 and Debian's Chromium 156 in the last bit for 0.1–18 % of inputs
 * (tests/determinism.test.ts), so one input gave different tables in the browser and the CLI.
 * The results are those of stdlib's fdlibm ports (pure IEEE-754 arithmetic, no engine
 * intrinsics); Math.sqrt, abs, floor, round, trunc, min, max are exact by the standard and stay.
 *
 * sin, cos, sincos, exp, log, log10 and pow are our own code of the same fdlibm algorithms, written so
 * that V8 keeps every double unboxed in registers (stdlib's calls box doubles into heap numbers
 * across its non-inlined helpers: 48–160 B per call, most of a warm step's allocation). Their
 * rare paths (huge sin/cos arguments, subnormal or overflowing results, pow's special operands)
 * call stdlib itself, so the result is stdlib's everywhere; tests/det-math.test.ts checks every
 * bit against stdlib over millions of inputs.
 */
import acos from '@stdlib/math-base-special-acos';
import atan from '@stdlib/math-base-special-atan';
import atan2 from '@stdlib/math-base-special-atan2';
import stdlibCos from '@stdlib/math-base-special-cos';
import stdlibExp from '@stdlib/math-base-special-exp';
import stdlibExpm1 from '@stdlib/math-base-special-expm1';
import stdlibLog from '@stdlib/math-base-special-ln';
import stdlibLog10 from '@stdlib/math-base-special-log10';
import fdlibmPow from '@stdlib/math-base-special-pow';
import stdlibSin from '@stdlib/math-base-special-sin';

export { acos, atan, atan2 };

// One shared view of a double's words (little-endian, as on every engine we run on): index 1 is
// the high word (sign, exponent, top of the significand), index 0 the low word.
const F64 = new Float64Array(1);
const U32 = new Uint32Array(F64.buffer);
F64[0] = 1;
if (U32[1] !== 0x3ff00000) throw new Error('det-math: big-endian doubles are not supported');

// The words are read and written in place (`F64[0] = x; … U32[1]! | 0`), not through small helper
// functions: a helper V8 does not inline at a call site (it skips sites that were rare when the
// caller was compiled) boxes the double it gets or returns, and a high word above 2^30 too.

/**
 * 2^k for k = −1024…1023 at POW2[k + 1024] (halving is exact down to the subnormals). Where fdlibm
 * sets the exponent field of a normal double, we multiply by one of them: the same bits (nothing
 * rounds), without writing a word and reading the double back, which stalls store forwarding
 * (~5 ns on the critical path each).
 */
export const POW2 = new Float64Array(2048);
POW2[1024] = 1;
for (let k = 1; k < 1024; k++) POW2[1024 + k] = POW2[1023 + k]! * 2;
for (let k = 1; k <= 1024; k++) POW2[1024 - k] = POW2[1025 - k]! / 2;

/**
 * Arguments into the out-of-line bodies below and results back out. The exported functions are
 * tiny so that V8 inlines them at every call site; a call it does not inline boxes each double
 * argument and result into a fresh heap number, a typed array slot does not. Callers too large
 * for V8 to inline the wrappers into (helium's properties) use IO and the `…Stored` bodies
 * themselves: `IO[0] = x; IO[1] = y; powStored();` leaves x^y in IO[0] (powFromBase: several
 * exponents of one base), `IO[0] = a; sincos(IO);` sin a and cos a in IO[0] and IO[1].
 */
export const IO = new Float64Array(2);

// ---- sin, cos ----------------------------------------------------------------------------

const PIO4_HIGH = 0x3fe921fb; // |x| ≤ π/4 needs no reduction
const EXP_MASK_HIGH = 0x7ff00000;
/** Above this high word (|x| ≳ 2^19·π/2) stdlib reduces with the 1584-bit 2/π table. */
const MEDIUM_HIGH = 0x413921fb;
const INVPIO2 = 6.36619772367581382433e-1;
const PIO2_1 = 1.57079632673412561417e0; // first 33 bits of π/2
const PIO2_1T = 6.07710050650619224932e-11; // π/2 − PIO2_1
const PIO2_2 = 6.0771005063039659766e-11; // next 33 bits
const PIO2_2T = 2.02226624879595063154e-21;
const PIO2_3 = 2.0222662487111664558e-21; // next 33 bits
const PIO2_3T = 8.47842766036889956997e-32;

/** The remainder y0 + y1 in [−π/4, π/4] of the argument reduction. */
const REDUCED = new Float64Array(2);

/** Cody–Waite reduction of IO[0] by n·π/2 in three steps, as far as cancellation needs (fdlibm __ieee754_rem_pio2). */
function reduceMedium(j: number): number {
  const x = IO[0]!;
  const n = Math.round(x * INVPIO2);
  let r = x - n * PIO2_1;
  let w = n * PIO2_1T;
  // fdlibm goes on while y0's exponent field is more than 16 (then 49) below x's, j: y0 is
  // below 2^(j − 1023 − 16) (then 2^(j − 1023 − 49)), a power of two from POW2.
  let y0 = r - w;
  if (Math.abs(y0) < POW2[j - 15]!) {
    let t = r;
    w = n * PIO2_2;
    r = t - w;
    w = n * PIO2_2T - (t - r - w);
    y0 = r - w;
    if (Math.abs(y0) < POW2[j - 48]!) {
      t = r;
      w = n * PIO2_3;
      r = t - w;
      w = n * PIO2_3T - (t - r - w);
      y0 = r - w;
    }
  }
  REDUCED[0] = y0;
  REDUCED[1] = r - y0 - w;
  return n | 0;
}

/** One subtraction of k·π/2 (k = 1…4) from IO[0], |IO[0]| < 9π/4, as fdlibm does before the general case. */
function reduceBy(k: number): number {
  const x = IO[0]!;
  const tail = k * PIO2_1T;
  if (x > 0) {
    const z = x - k * PIO2_1;
    const y0 = z - tail;
    REDUCED[0] = y0;
    REDUCED[1] = z - y0 - tail;
    return k;
  }
  const z = x + k * PIO2_1;
  const y0 = z + tail;
  REDUCED[0] = y0;
  REDUCED[1] = z - y0 + tail;
  return -k;
}

/**
 * Quadrant of IO[0] with the remainder in REDUCED, for π/4 < |IO[0]| < 2^19·π/2. reduceMedium
 * gets x's exponent field (11 bits: a small integer crosses a call unboxed, a high word may not).
 */
function reduce(): number {
  F64[0] = IO[0]!;
  const ix = U32[1]! & 0x7fffffff;
  const j = ix >> 20;
  if (ix <= 0x400f6a7a) {
    // |x| ≤ 5π/4
    if ((ix & 0xfffff) === 0x921fb) return reduceMedium(j); // near a multiple of π/2: cancellation
    return reduceBy(ix <= 0x4002d97c ? 1 : 2);
  }
  if (ix <= 0x401c463b) {
    // |x| ≤ 9π/4
    if (ix <= 0x4015fdbc) return ix === 0x4012d97c ? reduceMedium(j) : reduceBy(3);
    return ix === 0x401921fb ? reduceMedium(j) : reduceBy(4);
  }
  return reduceMedium(j);
}

/**
 * io[0], io[1] = sin, cos of io[0]: the reduction to y0 + y1 on [−π/4, π/4], then fdlibm's
 * __kernel_sin and __kernel_cos of it (written out here, sharing z = y0²).
 */
function sinCosStored(io: Float64Array): void {
  const x = io[0]!;
  F64[0] = x;
  const ix = U32[1]! & 0x7fffffff;
  let y0 = x;
  let y1 = 0;
  let n = 0;
  if (ix > PIO4_HIGH) {
    if (ix >= MEDIUM_HIGH) {
      // huge, ∞ or NaN
      io[0] = stdlibSin(x);
      io[1] = stdlibCos(x);
      return;
    }
    IO[0] = x;
    n = reduce();
    y0 = REDUCED[0]!;
    y1 = REDUCED[1]!;
  } else if (ix < 0x3e400000) {
    io[1] = 1; // |x| < 2^-27: sin x = x (still in io[0]), cos x = 1
    return;
  }
  // For 2^-27 ≤ |x| < 2^-26 fdlibm's sin is x as well, and cos its kernel at (x, 0).
  const tiny = ix < 0x3e500000;
  const z = y0 * y0;
  const zz = z * z;
  const sr =
    8.33333333332248946124e-3 +
    z * (-1.98412698298579493134e-4 + z * 2.75573137070700676789e-6) +
    z * zz * (-2.50507602534068634195e-8 + z * 1.58969099521155010221e-10);
  const v = z * y0;
  const s = tiny ? x : y1 === 0 ? y0 + v * (-1.66666666666666324348e-1 + z * sr) : y0 - (z * (0.5 * y1 - v * sr) - y1 - v * -1.66666666666666324348e-1);
  let cr = z * (0.0416666666666666 + z * (-0.001388888888887411 + z * 0.00002480158728947673));
  cr += zz * zz * (-2.7557314351390663e-7 + z * (2.087572321298175e-9 + z * -1.1359647557788195e-11));
  const hz = 0.5 * z;
  const cw = 1 - hz;
  const c = cw + (1 - cw - hz + (z * cr - y0 * y1));
  switch (n & 3) {
    case 0:
      io[0] = s;
      io[1] = c;
      return;
    case 1:
      io[0] = c;
      io[1] = -s;
      return;
    case 2:
      io[0] = -s;
      io[1] = -c;
      return;
    default:
      io[0] = -c;
      io[1] = s;
  }
}

export function sin(x: number): number {
  IO[0] = x;
  sinCosStored(IO);
  return IO[0]!;
}

export function cos(x: number): number {
  IO[0] = x;
  sinCosStored(IO);
  return IO[1]!;
}

/**
 * io[0], io[1] = sin, cos of io[0], with one argument reduction for both. The argument comes in
 * the array too, so that no double crosses the call even where V8 does not inline it.
 */
export function sincos(io: Float64Array): void {
  sinCosStored(io);
}

// ---- exp, log ----------------------------------------------------------------------------

const LN2_HI = 6.9314718036912381649e-1;
const LN2_LO = 1.90821492927058770002e-10;
const LOG2_E = 1.442695040888963387;

export function exp(x: number): number {
  IO[0] = x;
  expStored();
  return IO[0]!;
}

/** IO[0] = e^IO[0]: x = k·ln2 + r, e^r by a rational fit, times 2^k (stdlib's exp; its edge cases go to it). */
export function expStored(): void {
  const x = IO[0]!;
  if (!(x > -708 && x < 709)) {
    IO[0] = stdlibExp(x); // NaN, ±∞, overflow, subnormal results
    return;
  }
  if (x > -3.725290298461914e-9 && x < 3.725290298461914e-9) {
    IO[0] = 1 + x; // |x| < 2^-28
    return;
  }
  const k = Math.trunc(x < 0 ? LOG2_E * x - 0.5 : LOG2_E * x + 0.5);
  const hi = x - k * LN2_HI;
  const lo = k * LN2_LO;
  const r = hi - lo;
  const t = r * r;
  const c =
    r -
    t *
      (0.16666666666666602 +
        t *
          (-0.0027777777777015593 +
            t * (0.00006613756321437934 + t * (-0.0000016533902205465252 + t * 4.1381367970572385e-8))));
  const y = 1 - (lo - (r * c) / (2 - c) - hi);
  // y·2^k: k in [−1021, 1023] and y in (0.7, 1.5), so the result is normal and the exponent just
  // shifts (fdlibm adds k to y's exponent field).
  IO[0] = y * POW2[1024 + k]!;
}

const HALF_LN2 = 3.46573590279972654709e-1;
const LN2_HALFX3 = 1.03972077083991796413; // 1.5·ln2
const LN2_X56 = 3.88162421113569373274e1; // 56·ln2

export function expm1(x: number): number {
  IO[0] = x;
  expm1Stored();
  return IO[0]!;
}

/**
 * IO[0] = e^IO[0] − 1 (fdlibm s_expm1.c, as stdlib's expm1): x = k·ln2 + r with the rounding error
 * of r in c, e^r − 1 by a rational fit, scaled by 2^k; −1 at x ≤ −56·ln2, ±0 and NaN as given; x ≥ 56·ln2 goes to stdlib.
 */
export function expm1Stored(): void {
  const x0 = IO[0]!;
  const ax = Math.abs(x0);
  if (x0 <= -LN2_X56) {
    IO[0] = -1; // e^x below half an ulp of 1, −∞ included (a gas flow that meets a long wall)
    return;
  }
  if (x0 === 0 || Number.isNaN(x0)) return; // ±0 and NaN as they came
  if (!(ax < LN2_X56)) {
    IO[0] = stdlibExpm1(x0); // 56·ln2 ≤ x: near or past overflow
    return;
  }
  let x = x0;
  let k = 0;
  let c = 0;
  if (ax > HALF_LN2) {
    // k = ±1 below 1.5·ln2: x ∓ ln2_hi and ±ln2_lo, written as k·… (the same doubles) so that hi
    // and lo are computed in both branches: a module constant on one side of a branch made V8
    // keep lo tagged, boxing the other side.
    k = ax < LN2_HALFX3 ? (x0 < 0 ? -1 : 1) : (x0 < 0 ? LOG2_E * x0 - 0.5 : LOG2_E * x0 + 0.5) | 0;
    const hi = x0 - k * LN2_HI; // exact
    const lo = k * LN2_LO;
    x = hi - lo;
    c = hi - x - lo;
  } else if (ax < 5.551115123125783e-17) {
    return; // |x| < 2^-54 (fdlibm: its high word below 0x3c900000): x itself (still in IO[0])
  }
  const halfX = 0.5 * x;
  const z = x * halfX;
  const r1 =
    1 + z * (-0.03333333333333313 + z * (0.0015873015872548146 + z * (-0.0000793650757867488 + z * (0.000004008217827329362 + z * -2.0109921818362437e-7))));
  let t = 3 - r1 * halfX;
  let e = z * ((r1 - t) / (6 - x * t));
  if (k === 0) {
    IO[0] = x - (x * e - z);
    return;
  }
  const twoPowK = POW2[1024 + k]!;
  e = x * (e - c) - c;
  e -= z;
  if (k === -1) IO[0] = 0.5 * (x - e) - 0.5;
  else if (k === 1) IO[0] = x < -0.25 ? -2 * (e - (x + 0.5)) : 1 + 2 * (x - e);
  else if (k <= -2) IO[0] = (1 - (e - x)) * twoPowK - 1; // |k| ≤ 56 here: no overflow path
  else if (k < 20) {
    t = 1 - POW2[1024 - k]!; // exact for k < 53
    IO[0] = (t - (e - x)) * twoPowK;
  } else {
    t = POW2[1024 - k]!; // 2^−k
    IO[0] = (x - (e + t) + 1) * twoPowK;
  }
}

/** k and the top 20 significand bits of x, as splitLog leaves them. */
const SPLIT = new Int32Array(2);

/**
 * Normal x = IO[0] > 0 as 2^k·(1 + f), 1 + f in [√2/2, √2) (fdlibm's log reduction): f in IO[1],
 * k in SPLIT. Nothing crosses the call as a double, should V8 not inline it.
 */
function splitLog(): void {
  const x = IO[0]!;
  F64[0] = x;
  const high = U32[1]! | 0;
  const hx = high & 0xfffff;
  const i = (hx + 0x95f64) & 0x100000;
  const k = (high >> 20) - 1023 + (i >> 20);
  SPLIT[0] = k;
  SPLIT[1] = hx;
  IO[1] = x * POW2[1024 - k]! - 1; // fdlibm sets x's exponent to 0 or −1: x·2^-k
}

export function log(x: number): number {
  IO[0] = x;
  logStored();
  return IO[0]!;
}

/** IO[0] = ln IO[0] (fdlibm __ieee754_log, as stdlib's ln). */
export function logStored(): void {
  const x = IO[0]!;
  F64[0] = x;
  const high = U32[1]! | 0;
  if (!(x > 0) || high < 0x00100000 || high >= EXP_MASK_HIGH) {
    IO[0] = stdlibLog(x); // ≤ 0, NaN, subnormal, ∞
    return;
  }
  splitLog();
  const f = IO[1]!;
  const k = SPLIT[0]!;
  const hx = SPLIT[1]!;
  if ((0xfffff & (2 + hx)) < 3) {
    // |f| < 2^-20
    const r = f * f * (0.5 - 0.33333333333333333 * f);
    if (f === 0) IO[0] = k === 0 ? 0 : k * LN2_HI + k * LN2_LO;
    else IO[0] = k === 0 ? f - r : k * LN2_HI - (r - k * LN2_LO - f);
    return;
  }
  const s = f / (2 + f);
  const r = logSeries(s);
  if (((hx - 0x6147a) | (0x6b851 - hx)) > 0) {
    const hfsq = 0.5 * f * f;
    IO[0] = k === 0 ? f - (hfsq - s * (hfsq + r)) : k * LN2_HI - (hfsq - (s * (hfsq + r) + k * LN2_LO) - f);
  } else {
    IO[0] = k === 0 ? f - s * (f - r) : k * LN2_HI - (s * (f - r) - k * LN2_LO - f);
  }
}

/**
 * The series of log((1 + s)/(1 − s)) − 2s − 2s³/3 … in z = s² (fdlibm's Lg1…Lg7), shared by log
 * and log10. Small enough for V8 to inline wherever it is called, which is all a double argument
 * needs not to be boxed.
 */
function logSeries(s: number): number {
  const z = s * s;
  const w = z * z;
  const t1 = w * (0.3999999999940942 + w * (0.22222198432149784 + w * 0.15313837699209373));
  const t2 = z * (0.6666666666666735 + w * (0.2857142874366239 + w * (0.1818357216161805 + w * 0.14798198605116586)));
  return t2 + t1;
}

export function log10(x: number): number {
  IO[0] = x;
  log10Stored();
  return IO[0]!;
}

const IVLN10_HI = 4.34294481878168880939e-1; // 1/ln10, 33 bits
const IVLN10_LO = 2.50829467116452752298e-11;
const LOG10_2_HI = 3.01029995663611771306e-1; // log10(2), 33 bits
const LOG10_2_LO = 3.69423907715893078616e-13;

/** IO[0] = log10 IO[0] (FreeBSD's e_log10.c as stdlib ports it: log1p's kernel, in extra precision). */
export function log10Stored(): void {
  const x = IO[0]!;
  // x = 2^e·m with m in [1, 2), for the exponent e of the last call where it fits (the friction
  // factor's iterations keep it): no word is read, which would wait on store forwarding.
  let e = log10Exponent;
  let m = x * POW2[1024 - e]!;
  if (!(m >= 1 && m < 2)) {
    if (!(x >= 2.2250738585072014e-308 && x < Infinity)) {
      IO[0] = stdlibLog10(x); // ≤ 0, NaN, subnormal, ∞
      return;
    }
    F64[0] = x;
    e = ((U32[1]! | 0) >> 20) - 1023;
    log10Exponent = e;
    m = x * POW2[1024 - e]!;
  }
  if (x === 1) {
    IO[0] = 0;
    return;
  }
  // fdlibm's reduction (splitLog) from m: k is e + 1 where m's top 20 fraction bits reach
  // 0x6a09c (1 + f beyond √2), and f = x·2^-k − 1, m/2 − 1 then (exact)
  const past = m >= SQRT2_HIGH;
  const k = past ? e + 1 : e;
  const f = (past ? m * 0.5 : m) - 1;
  const hfsq = 0.5 * f * f;
  const s = f / (2 + f);
  const r = s * (hfsq + logSeries(s));
  F64[0] = f - hfsq;
  U32[0] = 0;
  const hi = F64[0]!;
  const lo = f - hi - hfsq + r;
  const y2 = k * LOG10_2_HI;
  const valHi = hi * IVLN10_HI;
  const valLo = k * LOG10_2_LO + (lo + hi) * IVLN10_LO + lo * IVLN10_HI;
  const w = y2 + valHi;
  IO[0] = valLo + (y2 - w + valHi) + w;
}

/** The exponent log10Stored tries first. */
let log10Exponent = 0;
/** 1 + 0x6a09c·2^-20: where fdlibm's (hx + 0x95f64) & 0x100000 turns on. */
const SQRT2_HIGH = 1 + 0x6a09c * 2 ** -20;

// ---- pow ---------------------------------------------------------------------------------

const CP = 9.61796693925975554329e-1; // 2/(3·ln2)
const CP_HI = 9.61796700954437255859e-1;
const CP_LO = -7.02846165095275826516e-9;
const DP_HI = 5.84962487220764160156e-1; // log2(1.5)
const DP_LO = 1.35003920212974897128e-8;
const POW_LN2 = 6.93147180559945309417e-1;
const POW_LN2_HI = 6.93147182464599609375e-1;
const POW_LN2_LO = -1.90465429995776804525e-9;

/**
 * Whether x = base[0] is a base of fdlibm __ieee754_pow's general case: finite, normal, positive
 * and not 1 (its high word in [0x00100000, 0x7ff00000)). An array, not a double, crosses the
 * call, should V8 not inline it.
 */
function isGeneralBase(base: Float64Array): boolean {
  const x = base[0]!;
  return x >= 2.2250738585072014e-308 && x < Infinity && x !== 1;
}

/**
 * base[1] + base[2] = log2(base[0]) in extra precision (fdlibm's t1 + t2), for a base in the
 * general case (isGeneralBase): n + log2(ax) with ax = x·2^-n scaled to near 1 or 1.5.
 */
function log2Base(base: Float64Array): void {
  const x = base[0]!;
  F64[0] = x;
  const ahx = U32[1]! | 0;
  let n = (ahx >> 20) - 1023;
  const j = ahx & 0xfffff;
  let k = 0;
  // ax's top 21 bits with the last one cleared, as fdlibm builds them into ht below
  let axHigh = 1 + (j & ~1) * 2 ** -20;
  if (j <= 0x3988e) k = 0;
  else if (j < 0xbb67a) k = 1;
  else {
    n += 1;
    axHigh *= 0.5;
  }
  // fdlibm sets ax's high word: an exact scaling by a power of two (x is normal)
  const ax = x * POW2[1024 - n]!;
  const bp = k === 0 ? 1 : 1.5;
  let u = ax - bp;
  let v = 1 / (ax + bp);
  const ss = u * v;
  F64[0] = ss;
  U32[0] = 0;
  const hs = F64[0]!;
  let ht = axHigh + bp;
  let lt = ax - (ht - bp);
  const ls = v * (u - hs * ht - hs * lt);
  let s2 = ss * ss;
  let r =
    s2 *
    s2 *
    (0.5999999999999946 +
      s2 *
        (0.4285714285785502 +
          s2 * (0.33333332981837743 + s2 * (0.272728123808534 + s2 * (0.23066074577556175 + s2 * 0.20697501780033842)))));
  r += ls * (hs + ss);
  s2 = hs * hs;
  F64[0] = 3 + s2 + r;
  U32[0] = 0;
  ht = F64[0]!;
  lt = r - (ht - 3 - s2);
  u = hs * ht;
  v = ls * ht + lt * ss;
  F64[0] = u + v;
  U32[0] = 0;
  const hpl = F64[0]!;
  const lpl = v - (hpl - u);
  const hz = CP_HI * hpl;
  const lz = CP_LO * hpl + lpl * CP + (k === 0 ? 0 : DP_LO);
  const dp = k === 0 ? 0 : DP_HI;
  F64[0] = hz + lz + dp + n;
  U32[0] = 0;
  const t1 = F64[0]!;
  base[1] = t1;
  base[2] = lz - (t1 - n - dp - hz);
}

/**
 * Exponents of pow, each as [y, y1, y − y1], y1 being y with its low word cleared (fdlibm's split
 * for y·log2(x) in extra precision). For constant exponents they are made once (powWithStored,
 * powsFromBase): neither the split (a word write, which stalls store forwarding) nor the tests of
 * y for pow's special values are then repeated at each call.
 */
export type PowExponents = Float64Array;

/** Up to this many exponents of one base are evaluated together (powsFromBase). */
const MAX_EXPONENTS = 8;

/**
 * Constant exponents; none may be one of powSpecial's values (0, 1, 2, 3, 4, ±0.5, −1, NaN, ±∞,
 * |y| ≥ 2^31).
 */
export function powExponents(...ys: number[]): PowExponents {
  if (ys.length < 1 || ys.length > MAX_EXPONENTS) throw new Error(`det-math: 1 to ${MAX_EXPONENTS} exponents, not ${ys.length}`);
  const e = new Float64Array(3 * ys.length);
  ys.forEach((y, k) => {
    IO[1] = y;
    if (!setPowExponent(e, k)) throw new Error(`det-math: ${y} is a special exponent of pow`);
  });
  return e;
}

/**
 * Exponent k of e becomes y = IO[1] (a variable one, split here), if y is in pow's general case
 * for every general base; if not (false), e is left as it was and the caller takes pow itself.
 * IO[0] may change.
 */
export function setPowExponent(e: PowExponents, k: number): boolean {
  // a base that takes the general case for every exponent but the special ones
  if (powSpecial(GENERAL_BASE)) return false;
  splitExponent(e, k);
  return true;
}

const GENERAL_BASE = Float64Array.of(3, 0, 0);

/** Exponent k of e becomes y = IO[1], split (no double crosses the call: it would be boxed). */
function splitExponent(e: PowExponents, k: number): void {
  const y = IO[1]!;
  e[3 * k] = y;
  F64[0] = y;
  U32[0] = 0;
  const y1 = F64[0]!;
  e[3 * k + 1] = y1;
  e[3 * k + 2] = y - y1;
}

/** The exponent of exp2Base, split each call. */
const VARIABLE_EXPONENT = new Float64Array(3);

/** IO[0] = base[0]^IO[1] from log2Base's t1 + t2, for x and y in the general case (powSpecial). */
function exp2Base(base: Float64Array): void {
  splitExponent(VARIABLE_EXPONENT, 0);
  exp2Exponents(base, VARIABLE_EXPONENT, IO);
}

/** exp2Exponents' state between its two passes, per exponent. */
const STAGE_LP = new Float64Array(MAX_EXPONENTS);
const STAGE_HP = new Float64Array(MAX_EXPONENTS);
const STAGE_M = new Int32Array(MAX_EXPONENTS);
/** STAGE_M's mark of an exponent past the range (m itself is within ±1100). */
const OUT_OF_RANGE = 1 << 30;

/**
 * out[k] = base[0]^y_k from log2Base's t1 + t2, for a general base and exponents in the general
 * case: y·log2(x) as hp + lp, then 2^(hp+lp) = 2^m · 2^(frac). Past the range (|y·log2 x| ≥
 * 1022) it is stdlib's. Each pass runs over all exponents, so that the processor overlaps their
 * independent chains (one exponent after another, each pow's latency would add up).
 */
function exp2Exponents(base: Float64Array, e: PowExponents, out: Float64Array): void {
  const n = e.length / 3;
  const t1 = base[1]!;
  const t2 = base[2]!;
  for (let k = 0; k < n; k++) {
    const lp = e[3 * k + 2]! * t1 + e[3 * k]! * t2;
    let hp = e[3 * k + 1]! * t1;
    F64[0] = lp + hp;
    const jz = U32[1]! | 0;
    const iz = jz & 0x7fffffff;
    let m = 0;
    if (iz >= 0x408ff000) m = OUT_OF_RANGE; // near or past overflow and underflow
    else if (iz > 0x3fe00000) {
      // |z| > 0.5: split off the nearest integer m (fdlibm builds it as a double from words)
      const nn = jz + (0x00100000 >> (((iz >> 20) - 1023) + 1));
      const kk = ((nn & 0x7fffffff) >> 20) - 1023;
      m = ((nn & 0xfffff) | 0x00100000) >> (20 - kk);
      if (jz < 0) m = -m;
      hp -= m;
    }
    STAGE_LP[k] = lp;
    STAGE_HP[k] = hp;
    STAGE_M[k] = m;
  }
  for (let k = 0; k < n; k++) {
    const m = STAGE_M[k]!;
    if (m === OUT_OF_RANGE) {
      out[k] = fdlibmPow(base[0]!, e[3 * k]!);
      continue;
    }
    const lp = STAGE_LP[k]!;
    const hp = STAGE_HP[k]!;
    F64[0] = lp + hp;
    U32[0] = 0;
    const t = F64[0]!;
    const uu = t * POW_LN2_HI;
    const vv = (lp - (t - hp)) * POW_LN2 + t * POW_LN2_LO;
    let z = uu + vv;
    const w = vv - (z - uu);
    const tt = z * z;
    const tz =
      z -
      tt *
        (0.16666666666666602 +
          tt *
            (-0.0027777777777015593 +
              tt * (0.00006613756321437934 + tt * (-0.0000016533902205465252 + tt * 4.1381367970572385e-8))));
    const rr = (z * tz) / (tz - 2) - (w + z * w);
    z = 1 - (rr - z);
    // z·2^m: fdlibm adds m to z's exponent, or for a subnormal result rounds once in ldexp, as a
    // multiplication by 2^m does (|m| ≤ 1022: 2^m is normal)
    out[k] = z * POW2[1024 + m]!;
  }
}

/**
 * IO[0] = x^y for x = base[0], y = IO[1] and true, unless fdlibm takes its general case (false):
 * fdlibm's exact shortcuts for y come first, for every x; then ECMAScript's special values (NaN^0
 * = 1, 1^NaN and (−1)^±∞ = NaN, where C and stdlib differ); stdlib for x ≤ 0, 1, subnormal or ∞,
 * and for |y| ≥ 2^31·(1 + 2^-20) (y's high word above 0x41e00000).
 */
function powSpecial(base: Float64Array): boolean {
  const x = base[0]!;
  const y = IO[1]!;
  if (y === 0) IO[0] = 1;
  else if (Number.isNaN(y) || (Math.abs(x) === 1 && !Number.isFinite(y))) IO[0] = NaN;
  else if (y === 1) IO[0] = x;
  else if (y === 2) IO[0] = x * x;
  else if (y === -1) IO[0] = 1 / x;
  else if (y === 0.5) IO[0] = Math.sqrt(x);
  else if (y === -0.5) IO[0] = 1 / Math.sqrt(x);
  else if (y === 3) IO[0] = x * x * x;
  else if (y === 4) IO[0] = x * x * (x * x);
  else if (isGeneralBase(base) && Math.abs(y) < 2147485696) return false;
  // +0^y as fdlibm gives it: frequent (a wall at its fluid's temperature), and a call to stdlib boxes its doubles
  else if (x === 0 && 1 / x > 0) IO[0] = y > 0 ? 0 : Infinity;
  else IO[0] = fdlibmPow(x, y);
  return true;
}

/** x^y with ECMAScript's special values: NaN^0 = 1, 1^NaN and (−1)^±∞ = NaN (C and stdlib differ there). */
export function pow(x: number, y: number): number {
  IO[0] = x;
  IO[1] = y;
  powStored();
  return IO[0]!;
}

const POW_BASE = new Float64Array(3);

/** IO[0] = IO[0]^IO[1], as pow. */
export function powStored(): void {
  POW_BASE[0] = IO[0]!;
  if (powSpecial(POW_BASE)) return;
  log2Base(POW_BASE);
  exp2Base(POW_BASE);
}

/** IO[0] = IO[0]^y for powExponents(y) (one exponent), as pow. */
export function powWithStored(e: PowExponents): void {
  POW_BASE[0] = IO[0]!;
  setPowBase(POW_BASE);
  powsFromBase(POW_BASE, e, IO);
}

/**
 * A base for several pows: `base[0] = x; setPowBase(base);` once, then `IO[1] = y;
 * powFromBase(base);` leaves pow(x, y) in IO[0], the same bits, for any y: fdlibm's log2(x) is
 * a function of x alone, so the shared part is computed once.
 */
export function newPowBase(): Float64Array {
  return new Float64Array(3);
}

/** Prepares base (its x in base[0]) for powFromBase. */
export function setPowBase(base: Float64Array): void {
  if (isGeneralBase(base)) log2Base(base);
}

/** IO[0] = base[0]^IO[1], as pow, with setPowBase's log2 of the base. */
export function powFromBase(base: Float64Array): void {
  if (!powSpecial(base)) exp2Base(base);
}

/** out[k] = base[0]^y_k for the exponents of powExponents, as pow, with setPowBase's log2 of the base. */
export function powsFromBase(base: Float64Array, e: PowExponents, out: Float64Array): void {
  if (isGeneralBase(base)) {
    exp2Exponents(base, e, out);
    return;
  }
  for (let k = 0; k < e.length / 3; k++) {
    IO[1] = e[3 * k]!;
    powSpecial(base);
    out[k] = IO[0]!;
  }
}
