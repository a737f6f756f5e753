/**
 * Math.pow as the Java reference computes it, as closely as cheaply possible. HotSpot's
 * Math.pow (the Intel libm intrinsic) is within about half an ulp, while V8's Math.pow is one
 * ulp off for about 8% of inputs, enough to change the Engine's exit pressure in the last digit.
 * `javaPow` evaluates exp(y·ln x) in double-double arithmetic (about 75 bits) and rounds once; on
 * 200 000 sampled inputs it equals Java 17's Math.pow in 99.95% of cases (V8's Math.pow: 92%).
 * About 0.2 µs a call (V8 Math.pow: ~0.03 µs), so keep it to the places where the reference
 * numbers depend on it.
 */
import * as det from './det-math.js';

// ln 2 in three parts; the first two have 40 significant bits, so k·part is exact for |k| < 2^13.
const LN2_A = 0.6931471805601177;
const LN2_B = -1.7239444525610826e-13;
const LN2_C = -4.00865610552017e-26;
const INV_LN2 = 1.4426950408889634;
/** exp(r) is evaluated at r/2^SQUARINGS and squared back. */
const SQUARINGS = 10;
const TAYLOR_TERMS = 9;
/** Dekker's splitter 2^27 + 1. */
const SPLIT = 134217729;
/** Beyond these the fast path hands over to Math.pow (overflow, subnormal results, huge x). */
const MAX_EXP_ARG = 708;
const MIN_X = det.pow(2, -1000);
const MAX_X = det.pow(2, 1000);

/**
 * Arguments and results of the …Stored bodies: the exported functions are a store, a call and a
 * load, small enough for V8 to inline at every call site, so that no double crosses the call of
 * the large body (which would box each one). Callers that V8 does not let inline even the wrapper
 * write IO themselves.
 */
export const IO = new Float64Array(2);

/** Result of the double-double helpers, R[0] + R[1] (a typed array is faster than module lets). */
const R = new Float64Array(2);

/** R = a·b exactly (Dekker; |a|, |b| < 2^996). */
function twoProd(a: number, b: number): void {
  const p = a * b;
  let c = SPLIT * a;
  const ah = c - (c - a);
  const al = a - ah;
  c = SPLIT * b;
  const bh = c - (c - b);
  const bl = b - bh;
  R[0] = p;
  R[1] = ah * bh - p + ah * bl + al * bh + al * bl;
}

/** R = a + b exactly. */
function twoSum(a: number, b: number): void {
  const s = a + b;
  const bb = s - a;
  R[0] = s;
  R[1] = a - (s - bb) + (b - bb);
}

/** R = (ah, al) · (bh, bl), double-double. */
function ddMul(ah: number, al: number, bh: number, bl: number): void {
  twoProd(ah, bh);
  const h = R[0];
  const l = R[1] + (ah * bl + al * bh);
  R[0] = h + l;
  R[1] = l - (R[0] - h);
}

/** R = (ah, al) + (bh, bl), double-double. */
function ddAdd(ah: number, al: number, bh: number, bl: number): void {
  twoSum(ah, bh);
  const h = R[0];
  const l = R[1] + al + bl;
  R[0] = h + l;
  R[1] = l - (R[0] - h);
}

/** R = exp(ah + al) for |ah| ≤ MAX_EXP_ARG, by Taylor series and squarings (slow; builds the table). */
function ddExpSeries(ah: number, al: number): void {
  const k = Math.round(ah * INV_LN2);
  // r = a − k·ln2: the first subtraction is exact (Sterbenz), the rest is double-double.
  twoSum(ah - k * LN2_A, -k * LN2_B);
  const r0h = R[0];
  const r0l = R[1] + (al - k * LN2_C);
  const rh0 = r0h + r0l;
  const rl0 = r0l - (rh0 - r0h);
  const scale = det.pow(2, -SQUARINGS);
  const sh = rh0 * scale;
  const sl = rl0 * scale;
  // expm1(s) = s·(1 + s/2·(1 + s/3·(1 + …))), Horner in double-double.
  let th = 1;
  let tl = 0;
  for (let i = TAYLOR_TERMS; i >= 2; i--) {
    ddMul(th, tl, sh, sl);
    const mh = R[0];
    const ml = R[1];
    const qh = mh / i;
    twoProd(qh, i);
    const ql = (mh - R[0] - R[1] + ml) / i;
    ddAdd(1, 0, qh, ql);
    th = R[0];
    tl = R[1];
  }
  ddMul(th, tl, sh, sl);
  let eh = R[0];
  let el = R[1];
  // (1 + e)² − 1 = 2e + e², which keeps the small value at full relative precision.
  for (let i = 0; i < SQUARINGS; i++) {
    ddMul(eh, el, eh, el);
    ddAdd(2 * eh, 2 * el, R[0], R[1]);
    eh = R[0];
    el = R[1];
  }
  ddAdd(1, 0, eh, el);
  const p = det.pow(2, k); // exact for integer k
  R[0] *= p;
  R[1] *= p;
}

/** exp is reduced by multiples of ln2/EXP_TABLE_SIZE; 2^(j/EXP_TABLE_SIZE) comes from a table. */
const EXP_TABLE_SIZE = 64;
// ln2/64 in three parts; the first two have at most 32 significant bits, so k·part is exact
// for every |k| < 2^20 that a finite result needs.
const LN2_64_A = Math.round((LN2_A / EXP_TABLE_SIZE) * 2 ** 37) / 2 ** 37;
const LN2_64_REST = (LN2_A / EXP_TABLE_SIZE - LN2_64_A) + LN2_B / EXP_TABLE_SIZE;
const LN2_64_B = Math.round(LN2_64_REST * 2 ** 69) / 2 ** 69;
const LN2_64_C = LN2_64_REST - LN2_64_B + LN2_C / EXP_TABLE_SIZE;
const EXP_HI = new Float64Array(EXP_TABLE_SIZE);
const EXP_LO = new Float64Array(EXP_TABLE_SIZE);
for (let j = 0; j < EXP_TABLE_SIZE; j++) {
  ddExpSeries((j * LN2_A) / EXP_TABLE_SIZE, (j * LN2_B) / EXP_TABLE_SIZE + (j * LN2_C) / EXP_TABLE_SIZE);
  EXP_HI[j] = R[0];
  EXP_LO[j] = R[1];
}

/**
 * R = exp(R[0] + R[1]) for |R[0]| ≤ MAX_EXP_ARG: exp(z) = 2^(k/64)·exp(r) with |r| ≤ ln2/128,
 * the power of two from the table, exp(r) − 1 = r + r²/2 (double-double) + r³·(…) (double). About
 * 2^-75 relative, far inside what the final rounding needs. The argument comes in R, not as
 * parameters: a call that V8 does not inline would box them.
 */
function ddExp(): void {
  const ah = R[0]!;
  const al = R[1]!;
  const k = Math.round(ah * (EXP_TABLE_SIZE * INV_LN2));
  twoSum(ah - k * LN2_64_A, -k * LN2_64_B);
  const r0 = R[0];
  const r1 = R[1] + (al - k * LN2_64_C);
  const rh = r0 + r1;
  const rl = r1 - (rh - r0);
  twoProd(rh, rh);
  const sqh = R[0] * 0.5;
  const sql = (R[1] + 2 * rh * rl) * 0.5;
  const tail = rh * rh * rh * (1 / 6 + rh * (1 / 24 + rh * (1 / 120 + rh * (1 / 720 + rh * (1 / 5040)))));
  ddAdd(rh, rl, sqh, sql + tail);
  const j = k & (EXP_TABLE_SIZE - 1);
  const th = EXP_HI[j]!;
  const tl = EXP_LO[j]!;
  ddMul(th, tl, R[0], R[1]);
  ddAdd(th, tl, R[0], R[1]);
  const p = det.POW2[(k - j) / EXP_TABLE_SIZE + 1024]!; // 2^m, |m| ≤ 1022 (a call would box it)
  R[0] *= p;
  R[1] *= p;
}

/**
 * x^n for a small integer n ≥ 0, correctly rounded, as Java's Math.pow gives it. V8 multiplies
 * repeatedly and is one ulp off for about 10% of arguments when n ≥ 3 (visible in the tank's
 * trace at engine-on step 5); the product is carried in double-double precision instead.
 */
export function javaPowInt(x: number, n: number): number {
  IO[0] = x;
  javaPowIntStored(n);
  return IO[0]!;
}

/** IO[0] = javaPowInt(IO[0], n). */
export function javaPowIntStored(n: number): void {
  const x = IO[0]!;
  // Up to n = 2 a single rounding is exact already.
  if (n === 0) IO[0] = 1;
  else if (n === 1) IO[0] = x;
  else if (n === 2) IO[0] = x * x;
  else {
    const powers = carriedPowers(n);
    javaPowersStored(n, powers);
    IO[0] = powers[n]!;
  }
}

/** Scratch for the powers javaPowInt and javaPowSeries need, grown (once) for a larger n. */
let carried = new Float64Array(16);
function carriedPowers(n: number): Float64Array {
  if (carried.length <= n) carried = new Float64Array(n + 1);
  return carried;
}

/**
 * Σ c[i]·x^i summed in index order, each power as javaPowInt gives it (Java code that writes
 * `c[i] * Math.pow(x, i)`). The double-double power is carried from one index to the next,
 * which yields the same roundings as computing every power afresh.
 */
export function javaPowSeries(c: readonly number[], x: number): number {
  IO[0] = x;
  javaPowSeriesStored(c);
  return IO[0]!;
}

/** IO[0] = javaPowSeries(c, IO[0]). */
export function javaPowSeriesStored(c: readonly number[]): void {
  const x = IO[0]!;
  const n = c.length;
  let s = 0;
  if (n > 0) s = 0 + c[0]! * 1;
  if (n > 1) s = s + c[1]! * x;
  if (n > 2) {
    const powers = carriedPowers(n - 1);
    javaPowersStored(n - 1, powers);
    for (let i = 2; i < n; i++) s = s + c[i]! * powers[i]!;
  }
  IO[0] = s;
}

/**
 * out[i] = x^i for i = 0 … n, the powers javaPowSeries uses (each correctly rounded, as javaPowInt
 * gives it: x·x for i = 2 is the carried product rounded once), so that several polynomials in x
 * or several powers of it share one evaluation.
 */
export function javaPowers(x: number, n: number, out: Float64Array): void {
  IO[0] = x;
  javaPowersStored(n, out);
}

/** javaPowers of IO[0]. */
export function javaPowersStored(n: number, out: Float64Array): void {
  const x = IO[0]!;
  out[0] = 1;
  if (n >= 1) out[1] = x;
  let t = SPLIT * x;
  const xh = t - (t - x);
  const xl = x - xh;
  let hi = x;
  let lo = 0;
  for (let i = 2; i <= n; i++) {
    const p = hi * x;
    t = SPLIT * hi;
    const hh = t - (t - hi);
    const hl = hi - hh;
    const e = hh * xh - p + hh * xl + hl * xh + hl * xl + lo * x;
    hi = p + e;
    lo = e - (hi - p);
    out[i] = Number.isFinite(hi) ? hi : det.pow(x, i);
  }
}

/** The correctly rounded x^y where that is cheap to guarantee; Math.pow at the edges. */
export function javaPow(x: number, y: number): number {
  IO[0] = x;
  IO[1] = y;
  javaPowStored();
  return IO[0]!;
}

/** IO[0] = javaPow(IO[0], IO[1]). */
export function javaPowStored(): void {
  const x = IO[0]!;
  const y = IO[1]!;
  if (y === 2) {
    IO[0] = x * x;
    return;
  }
  if (y === 0 || y === 1 || !Number.isFinite(y) || !isFastBase(IO, 0)) {
    if (x < 0 && Number.isInteger(y) && Number.isFinite(x)) {
      IO[0] = -x;
      javaPowStored();
      if (Math.abs(y) % 2 === 1) IO[0] = -IO[0]!;
      return;
    }
    IO[0] = det.pow(x, y);
    return;
  }
  if (y === 0.5) {
    IO[0] = Math.sqrt(x);
    return;
  }
  OWN_BASE[0] = x;
  lnOfBase(OWN_BASE);
  expOfProduct(OWN_BASE);
}

/** Whether javaPow takes its double-double path for x = a[i] (for some y); the array, not a double, crosses the call. */
function isFastBase(a: Float64Array, i: number): boolean {
  const x = a[i]!;
  return x > 0 && x !== 1 && x >= MIN_X && x <= MAX_X;
}

/**
 * A base for several javaPows: [x, ln x as lh + ll, 1 if x takes the double-double path].
 * `base[0] = x; setJavaPowBase(base);` once, then `IO[1] = y; javaPowFromBase(base);` leaves
 * javaPow(x, y) in IO[0], the same bits, for any y: ln x is a function of x alone.
 */
export function newJavaPowBase(): Float64Array {
  return new Float64Array(4);
}

/** Prepares base (its x in base[0]) for javaPowFromBase. */
export function setJavaPowBase(base: Float64Array): void {
  base[3] = isFastBase(base, 0) ? 1 : 0;
  if (base[3] === 1) lnOfBase(base);
}

/** IO[0] = javaPow(base[0], IO[1]), with setJavaPowBase's ln of the base. */
export function javaPowFromBase(base: Float64Array): void {
  const y = IO[1]!;
  if (base[3] === 0 || y === 2 || y === 0 || y === 1 || y === 0.5 || !Number.isFinite(y)) {
    IO[0] = base[0]!;
    javaPowStored();
    return;
  }
  expOfProduct(base);
}

/** javaPowStored's base. */
const OWN_BASE = new Float64Array(4);

/** ln x = l0 + δ − δ²/2 with δ = x/exp(l0) − 1, exp(l0) in double-double, into base[1] + base[2]. */
function lnOfBase(base: Float64Array): void {
  const x = base[0]!;
  const l0 = det.log(x);
  R[0] = l0;
  R[1] = 0;
  ddExp();
  const d = (x - R[0] - R[1]) / R[0];
  const lh = l0 + (d - 0.5 * d * d);
  base[1] = lh;
  base[2] = d - 0.5 * d * d - (lh - l0);
}

/** IO[0] = exp(y·ln x) for y = IO[1] and ln x in base, rounded once (Math.pow at the edges). */
function expOfProduct(base: Float64Array): void {
  const y = IO[1]!;
  twoProd(y, base[1]!);
  const ll = base[2]!;
  const ph = R[0] + (R[1] + y * ll);
  const pl = R[1] + y * ll - (ph - R[0]);
  if (!(Math.abs(ph) <= MAX_EXP_ARG)) {
    IO[0] = det.pow(base[0]!, y);
    return;
  }
  R[0] = ph;
  R[1] = pl;
  ddExp();
  IO[0] = R[0] + R[1];
}
