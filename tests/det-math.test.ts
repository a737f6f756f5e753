/**
 * worker/physics/det-math.ts's own sin, cos, sincos, exp, expm1, log, log10 and pow against stdlib's fdlibm
 * ports, which they must reproduce bit for bit (every table depends on it, in both profiles):
 * random inputs over the ranges the kernel uses, random bit patterns over all doubles, and the
 * edge cases (±0, subnormals, ±∞, NaN, reduction boundaries, pow's special operands). Any NaN
 * counts as equal to any NaN (no table shows a payload). pow is checked both whole and through
 * powFromBase's stored base. ~6 M comparisons, ~4 s.
 */
import stdlibCos from '@stdlib/math-base-special-cos';
import stdlibExp from '@stdlib/math-base-special-exp';
import stdlibExpm1 from '@stdlib/math-base-special-expm1';
import stdlibLog from '@stdlib/math-base-special-ln';
import stdlibLog10 from '@stdlib/math-base-special-log10';
import stdlibPow from '@stdlib/math-base-special-pow';
import stdlibSin from '@stdlib/math-base-special-sin';
import { describe, expect, it } from 'vitest';
import * as det from '../worker/physics/det-math.js';

/** xorshift128+ style generator: reproducible inputs, no Math.random. */
function generator(seed: number): () => number {
  let a = seed >>> 0 || 1;
  let b = 0x9e3779b9;
  return () => {
    let t = a ^ (a << 11);
    a = b;
    b = (b ^ (b >>> 19) ^ (t ^ (t >>> 8))) >>> 0;
    return b;
  };
}

const F64 = new Float64Array(1);
const U32 = new Uint32Array(F64.buffer);
function fromBits(high: number, low: number): number {
  U32[1] = high;
  U32[0] = low;
  return F64[0]!;
}
function hex(x: number): string {
  F64[0] = x;
  return `0x${U32[1]!.toString(16).padStart(8, '0')}${U32[0]!.toString(16).padStart(8, '0')}`;
}
function sameBits(a: number, b: number): boolean {
  return Object.is(a, b) || (Number.isNaN(a) && Number.isNaN(b));
}

type Source = (next: () => number) => number;
const uniform =
  (lo: number, hi: number): Source =>
  (next) =>
    lo + ((next() * 2 ** 21 + (next() >>> 11)) / 2 ** 53) * (hi - lo);
/** Any double at all, every exponent equally likely (subnormals, ∞ and NaN included). */
const anyBits: Source = (next) => fromBits(next(), next());
const positiveBits: Source = (next) => fromBits(next() & 0x7fffffff, next());
/** Within a few ulps of k·π/2 (|k| < 1000, every fifth up to 2^19: the medium reduction's whole range), where the argument reduction cancels most. */
const nearHalfPi: Source = (next) => {
  const k = next() % 5 === 0 ? (next() % 2 ** 20) - 2 ** 19 : (next() % 2000) - 1000;
  const base = k * (Math.PI / 2);
  F64[0] = base;
  U32[0] = (U32[0]! + (next() % 64) - 32) >>> 0;
  return F64[0]!;
};

const EDGES = [
  0, -0, Infinity, -Infinity, NaN, Number.MIN_VALUE, -Number.MIN_VALUE, 2.2250738585072014e-308,
  2.225073858507201e-308, Number.MAX_VALUE, -Number.MAX_VALUE, 1, -1, 2 ** -26, 2 ** -27, 2 ** -28, 2 ** -1022,
  ...[1, 2, 3, 4, 5, 6, 7, 8, 9].flatMap((k) => [(k * Math.PI) / 4, (-k * Math.PI) / 4]),
  2 ** 19 * (Math.PI / 2), 2 ** 20 * Math.PI, 1e22, -1e300, 709.782712893384, 709.79, -745.1332191019411, -745.14,
  -708, 709, 708.9999999999999, -707.9999999999999, 3.725290298461914e-9, -3.725290298461914e-9, 0.5, 1.5, 2, 10,
  Math.SQRT2, Math.SQRT1_2, 1 + 2 ** -52, 1 - 2 ** -53,
];

function inputs(sources: readonly [Source, number][], seed: number): Float64Array {
  const next = generator(seed);
  const total = sources.reduce((n, [, count]) => n + count, EDGES.length);
  const out = new Float64Array(total);
  out.set(EDGES);
  let i = EDGES.length;
  for (const [source, count] of sources) for (let k = 0; k < count; k++) out[i++] = source(next);
  return out;
}

function firstMismatch(xs: Float64Array, ours: (x: number) => number, theirs: (x: number) => number): string | undefined {
  for (const x of xs) {
    const a = ours(x);
    const b = theirs(x);
    if (!sameBits(a, b)) return `f(${x} = ${hex(x)}): ours ${hex(a)}, stdlib ${hex(b)}`;
  }
  return undefined;
}

const TRIG: [Source, number][] = [
  [uniform(-Math.PI, Math.PI), 300_000],
  [uniform(-100, 100), 300_000], // the nutation series' arguments, orbit angles
  [uniform(-1e6, 1e6), 100_000], // up to and past the three-step reduction's limit
  [nearHalfPi, 100_000],
  [anyBits, 200_000],
];

/** The reference for pow: stdlib with det-math's ECMAScript special values. */
function referencePow(x: number, y: number): number {
  if (y === 0) return 1;
  if (Number.isNaN(y) || (Math.abs(x) === 1 && !Number.isFinite(y))) return NaN;
  return stdlibPow(x, y);
}

describe('det-math is stdlib bit for bit', () => {
  it('sin, cos and sincos', () => {
    const xs = inputs(TRIG, 1);
    expect(firstMismatch(xs, det.sin, stdlibSin)).toBeUndefined();
    expect(firstMismatch(xs, det.cos, stdlibCos)).toBeUndefined();
    const pair = new Float64Array(2);
    const sincos = (x: number): Float64Array => ((pair[0] = x), det.sincos(pair), pair);
    expect(firstMismatch(xs, (x) => sincos(x)[0]!, stdlibSin)).toBeUndefined();
    expect(firstMismatch(xs, (x) => sincos(x)[1]!, stdlibCos)).toBeUndefined();
  });

  it('exp', () => {
    const xs = inputs(
      [
        [uniform(-1, 1), 200_000],
        [uniform(-760, 720), 300_000],
        [uniform(-1e-8, 1e-8), 50_000],
        [anyBits, 100_000],
      ],
      2,
    );
    expect(firstMismatch(xs, det.exp, stdlibExp)).toBeUndefined();
  });

  it('expm1', () => {
    // within a few ulps of ±ln2/2, ±1.5·ln2, ±56·ln2 and 2^-54, where the reduction changes
    const bounds = [0.34657359027997264, 1.039720770839918, 38.816242111356935, 2 ** -54];
    const nearExpm1Bounds: Source = (next) => {
      F64[0] = bounds[next() % bounds.length]! * (next() & 1 ? -1 : 1);
      U32[0] = (U32[0]! + (next() % 64) - 32) >>> 0;
      return F64[0]!;
    };
    const xs = inputs(
      [
        [uniform(-0.35, 0.35), 150_000],
        [uniform(-1.1, 1.1), 150_000], // k = ±1
        [uniform(-40, 40), 150_000], // every k up to ±56
        [uniform(-1e-15, 1e-15), 30_000],
        [nearExpm1Bounds, 20_000],
        [anyBits, 100_000],
      ],
      7,
    );
    expect(firstMismatch(xs, det.expm1, stdlibExpm1)).toBeUndefined();
  });

  it('log and log10', () => {
    const xs = inputs(
      [
        [uniform(0, 10), 200_000],
        [uniform(1 - 1e-5, 1 + 1e-5), 100_000],
        [uniform(0, 1e7), 100_000],
        [positiveBits, 200_000],
        [anyBits, 50_000],
      ],
      3,
    );
    expect(firstMismatch(xs, det.log, stdlibLog)).toBeUndefined();
    expect(firstMismatch(xs, det.log10, stdlibLog10)).toBeUndefined();
  });

  it('log10 in runs of one exponent (the exponent it tries first), around its reduction boundary', () => {
    // the significand tops next to 0x6a09c (where k steps up), 1 and 2 − ulp, for every exponent,
    // each run asked after a run of another exponent
    const next = generator(9);
    const tops = [0, 1, 0x6a09a, 0x6a09b, 0x6a09c, 0x6a09d, 0x80000, 0xffffe, 0xfffff];
    const xs: number[] = [];
    for (let high = 0x00100000; high < 0x7ff00000; high += 0x00100000) {
      for (const top of tops) for (const low of [0, 1, next(), 0xffffffff]) xs.push(fromBits(high + top, low));
    }
    expect(firstMismatch(Float64Array.from(xs), det.log10, stdlibLog10)).toBeUndefined();
  });

  it('powExponents refuses the exponents pow answers by a shortcut', () => {
    for (const y of [0, -0, 1, -1, 2, 3, 4, 0.5, -0.5, NaN, Infinity, -Infinity, 2 ** 31 + 2 ** 11]) {
      expect(() => det.powExponents(0.7, y), String(y)).toThrow(/special exponent/);
    }
    expect([...det.powExponents(-2, 0.75)].filter((_, i) => i % 3 === 0)).toEqual([-2, 0.75]);
    expect(() => det.powExponents()).toThrow(/1 to 8 exponents/);
  });

  it('setPowExponent takes a variable exponent into a set, unless pow answers it by a shortcut', () => {
    const e = det.powExponents(0.75, 0.75);
    const before = Float64Array.from(e);
    for (const y of [0, -0, 1, -1, 2, 3, 4, 0.5, -0.5, NaN, Infinity, -Infinity, 2 ** 31 + 2 ** 11]) {
      det.IO[1] = y;
      expect(det.setPowExponent(e, 1), String(y)).toBe(false);
      expect(e).toEqual(before);
    }
    det.IO[1] = -7.6351;
    expect(det.setPowExponent(e, 1)).toBe(true);
    expect(e.subarray(3)).toEqual(det.powExponents(-7.6351));
    expect(e.subarray(0, 3)).toEqual(before.subarray(0, 3));
  });

  it('pow, over the exponents the kernel uses, random ones and the special operands', () => {
    // constant exponents of the call sites (helium, heat transfer, bottle, tank, java-pow), and integers
    const kernelY = [0.75, 2 / 3, 0.15, 0.2498126, 0.618, -0.3286, -7.6351, 0.4489, 0.345, 0.33333, -2, 5, 0.8, 0.4, 0.3];
    // 2^31 + 2^11 is the first |y| past the general case (its high word 0x41e00001)
    const bigY = [2 ** 31, 2 ** 31 + 1, 2 ** 31 + 2 ** 11 - 2 ** -21, 2 ** 31 + 2 ** 11];
    const specialY = [0, -0, 1, -1, 2, 3, 4, 0.5, -0.5, 1.5, -3, ...bigY, ...bigY.map((y) => -y), 2 ** 64, 1e300, -1e300];
    const ys = [...kernelY, ...specialY, ...[...Array(41).keys()].map((i) => i - 20), Infinity, -Infinity, NaN];
    const xs = inputs(
      [
        [uniform(0, 2000), 30_000],
        [uniform(0.9, 1.1), 10_000],
        [positiveBits, 10_000],
        [uniform(-50, 50), 5_000],
      ],
      4,
    );
    const next = generator(5);
    const randomY = uniform(-40, 40);
    let mismatch: string | undefined;
    // pow and powFromBase, its base set once per x (and kept over several exponents)
    const base = det.newPowBase();
    const check = (x: number, y: number): void => {
      const b = referencePow(x, y);
      const a = det.pow(x, y);
      if (!Object.is(base[0], x)) {
        base[0] = x;
        det.setPowBase(base);
      }
      det.IO[1] = y;
      det.powFromBase(base);
      const c = det.IO[0]!;
      if (!mismatch && !sameBits(a, b)) mismatch = `pow(${x} = ${hex(x)}, ${y} = ${hex(y)}): ours ${hex(a)}, stdlib ${hex(b)}`;
      if (!mismatch && !sameBits(c, b)) mismatch = `powFromBase(${x} = ${hex(x)}, ${y} = ${hex(y)}): ours ${hex(c)}, stdlib ${hex(b)}`;
    };
    // the same constant exponents split once (powExponents), one by one and eight together, with and without a stored base
    const kernelExponents = kernelY.map((y) => det.powExponents(y));
    const allExponents = det.powExponents(...kernelY.slice(0, 8));
    const all = new Float64Array(8);
    const checkWith = (x: number, i: number): void => {
      const b = referencePow(x, kernelY[i]!);
      det.IO[0] = x;
      det.powWithStored(kernelExponents[i]!);
      const a = det.IO[0]!;
      det.powsFromBase(base, kernelExponents[i]!, det.IO);
      const c = det.IO[0]!;
      if (i < 8) {
        det.powsFromBase(base, allExponents, all);
        if (!mismatch && !sameBits(all[i]!, b)) mismatch = `powsFromBase(${x} = ${hex(x)}, ${kernelY[i]} of 8): ours ${hex(all[i]!)}, stdlib ${hex(b)}`;
      }
      if (!mismatch && !sameBits(a, b)) mismatch = `powWithStored(${x} = ${hex(x)}, ${kernelY[i]}): ours ${hex(a)}, stdlib ${hex(b)}`;
      if (!mismatch && !sameBits(c, b)) mismatch = `powsFromBase(${x} = ${hex(x)}, ${kernelY[i]}): ours ${hex(c)}, stdlib ${hex(b)}`;
    };
    for (const x of xs) {
      for (const y of ys) check(x, y);
      check(x, randomY(next));
      check(x, anyBits(next));
      for (let i = 0; i < kernelY.length; i++) checkWith(x, i);
    }
    for (let k = 0; k < 100_000; k++) {
      const x = anyBits(next);
      check(x, 0.75); // the base of checkWith
      checkWith(x, k % kernelY.length);
    }
    for (let k = 0; k < 300_000; k++) check(positiveBits(next), uniform(-1100, 1100)(next)); // over- and underflow
    for (let k = 0; k < 300_000; k++) check(anyBits(next), anyBits(next));
    for (let k = 0; k < 200_000; k++) check(uniform(0, 1e6)(next), uniform(-5, 5)(next));
    // where the reduction of x changes (significand bits 0x3988e, 0xbb67a), x near 2^1024 (its
    // scale 2^-1024 is subnormal), and y·log2(x) near the range's ends (±1022, −1074), the
    // result's exponent boundary 2^-1022, and half-integers (where m, the result's exponent, steps)
    const nearBoundaryX: Source = (next) => {
      const high = [0x3988e, 0x3988f, 0xbb679, 0xbb67a, 0xfffff, 0][next() % 6]! | (((next() % 2046) + 1) << 20);
      return fromBits(high, next());
    };
    const targets = [1022, -1022, 1021.5, -1021.5, -1022.5, 1023.5, -1074, -1075, 0.5, -0.5, 1.5, -1.5, 700.5, -700.5];
    for (let k = 0; k < 300_000; k++) {
      const x = k & 1 ? nearBoundaryX(next) : positiveBits(next);
      const target = k & 2 ? targets[next() % targets.length]! : Math.round(uniform(-1030, 1030)(next)) + 0.5;
      check(x, (target / Math.log2(x)) * (1 + uniform(-4e-15, 4e-15)(next)));
      check(x, randomY(next));
    }
    for (let k = 0; k < 20_000; k++) check(fromBits(0x7fe00000 | (next() & 0xfffff), next()), uniform(-1, 1)(next)); // x ≥ 2^1023
    // |y| around 2^31 + 2^11 with x near 1, where stdlib switches from log2(x) to a series for log(x)
    for (let k = 0; k < 50_000; k++) check(1 + uniform(-(2 ** -21), 2 ** -21)(next), (k & 1 ? 1 : -1) * (2 ** 31 + 2 ** 11 + uniform(-64, 64)(next)));
    for (let k = -1100; k <= 1100; k++) for (const x of [2, 2 + 2 ** -51, 1.9999999999999998, 4, 0.5]) check(x, k); // pow's powers of two
    expect(mismatch).toBeUndefined();
  });
});
