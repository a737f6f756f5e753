/**
 * The transcendental functions the kernel uses, the same bit for bit on every JavaScript engine.
 * ECMAScript leaves Math.sin, cos, exp, log, pow… implementation-defined, and they do differ:
 * between Node 20's V8 and Debian's Chromium 156 in the last bit for 0.1–18 % of inputs
 * (tests/determinism.test.ts), so one input gave different tables in the browser and the CLI.
 * These are the fdlibm algorithms as ported by stdlib (pure IEEE-754 arithmetic, no engine
 * intrinsics); Math.sqrt, abs, floor, round, min, max are exact by the standard and stay.
 */
import acos from '@stdlib/math-base-special-acos';
import atan from '@stdlib/math-base-special-atan';
import atan2 from '@stdlib/math-base-special-atan2';
import cos from '@stdlib/math-base-special-cos';
import exp from '@stdlib/math-base-special-exp';
import expm1 from '@stdlib/math-base-special-expm1';
import log from '@stdlib/math-base-special-ln';
import log10 from '@stdlib/math-base-special-log10';
import fdlibmPow from '@stdlib/math-base-special-pow';
import sin from '@stdlib/math-base-special-sin';

export { acos, atan, atan2, cos, exp, expm1, log, log10, sin };

/** x^y with ECMAScript's special values: NaN^0 = 1, 1^NaN and (−1)^±∞ = NaN (C and stdlib differ there). */
export function pow(x: number, y: number): number {
  if (y === 0) return 1;
  if (Number.isNaN(y) || (Math.abs(x) === 1 && !Number.isFinite(y))) return NaN;
  return fdlibmPow(x, y);
}
