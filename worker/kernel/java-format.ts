/**
 * Java 17 number and date formatting, as the reference JVM printed OSK's tables and replies:
 * `Double.toString` and `String.format(Locale.ENGLISH, format, value)` for the conversions
 * s S b B d f e E g G t T % n. Times are formatted in UTC (the reference JVM ran in UTC).
 *
 * Java 17 does not print the shortest decimal: its FloatingDecimal generator (Steele & White with
 * a symmetric half-ulp, strict interval ends, int/long fast paths that can overflow, an integer
 * path that rounds away "insignificant" digits) sometimes prints more digits, e.g.
 * 1.0E23 → "9.999999999999999E22". `%f`/`%e` round those digits half-up, not the binary value.
 * `javaDigits` models that generator; it was checked against the JVM on millions of values.
 */

export type JavaType = 'double' | 'int' | 'long' | 'boolean' | 'String';
export type JavaValue = number | string | boolean | null;

const BOXED: Record<JavaType, string> = {
  double: 'java.lang.Double',
  int: 'java.lang.Integer',
  long: 'java.lang.Long',
  boolean: 'java.lang.Boolean',
  String: 'java.lang.String',
};

/** A format Java would reject; `javaException` is the exception Java throws. */
export class JavaFormatError extends Error {
  override readonly name = 'JavaFormatError';
  constructor(
    readonly javaException: string,
    detail: string,
    readonly format: string,
  ) {
    super(`format "${format}": ${javaException}: ${detail}`);
  }
}

// ---------------------------------------------------------------------------------------------
// Digits (FloatingDecimal.BinaryToASCIIConverter)

/** value = 0.d1d2d3… × 10^exp; trailing zeros can occur (Java keeps them after a carry). */
interface Digits {
  readonly digits: string;
  readonly exp: number;
}

const bitsView = new DataView(new ArrayBuffer(8));
/** FloatingDecimal's exact-integer path covers binExp ≤ 62 (values below 2^63). */
const MAX_SMALL_BIN_EXP = 62;
const TWO_53 = 2 ** 53;
/** Bit length of 5^k as FloatingDecimal tabulates it (k ≤ 26), 3k beyond. */
const N5_BITS = Array.from({ length: 27 }, (_, k) => (k === 0 ? 0 : (5n ** BigInt(k)).toString(2).length));
const n5Bits = (k: number) => (k < 27 ? N5_BITS[k]! : k * 3);
const POW5: bigint[] = [];
const pow5 = (k: number) => POW5[k] ?? (POW5[k] = 5n ** BigInt(k));
const ctz32 = (v: number) => 31 - Math.clz32(v & -v);
const ZERO: Digits = { digits: '0', exp: 1 };

/**
 * Java's digits of a positive finite double; `compat` = Double.toString (else %f/%e/%g).
 * Where Java cannot differ from the shortest round-trip digits, those are taken from JS.
 */
function javaDigits(a: number, compat: boolean): Digits {
  if (a === 0) return ZERO;
  bitsView.setFloat64(0, a);
  const hi = bitsView.getUint32(0);
  const lo = bitsView.getUint32(4);
  const biased = hi >>> 20;
  const fhi = hi & 0xfffff;
  let binExp: number;
  let nSignificantBits: number;
  let tailZeros: number;
  if (biased === 0) {
    // Subnormal: normalise so the top bit sits where the hidden bit would be.
    const bitLen = fhi !== 0 ? 64 - Math.clz32(fhi) : 32 - Math.clz32(lo);
    const shift = 53 - bitLen;
    binExp = 1 - shift - 1023;
    nSignificantBits = bitLen;
    tailZeros = (lo !== 0 ? ctz32(lo) : 32 + ctz32(fhi)) + shift;
  } else {
    binExp = biased - 1023;
    nSignificantBits = 53;
    tailZeros = lo !== 0 ? ctz32(lo) : 32 + ctz32(fhi | 0x100000);
  }
  const nFractBits = 53 - tailZeros;
  const nTinyBits = Math.max(0, nFractBits - binExp - 1);

  if (nTinyBits === 0 && binExp <= MAX_SMALL_BIN_EXP) {
    // An integer below 2^63: exact digits, minus the low ones beyond the precision, rounded half-up.
    if (a < TWO_53) return trimmed(String(a), 0);
    let value = BigInt(a);
    const p2 = binExp - nSignificantBits - 1;
    const insignificant = p2 > 1 ? Math.floor(p2 * Math.LOG10E * Math.LN2) : 0;
    if (insignificant > 0) {
      const pow10 = 10n ** BigInt(insignificant);
      const residue = value % pow10;
      value /= pow10;
      if (residue >= pow10 >> 1n) value++;
    }
    return trimmed(value.toString(), insignificant);
  }

  // Estimate floor(log10(a)) from the tangent of log10 at 1.5 (may be one too high).
  bitsView.setUint32(0, 0x3ff00000 | fhi);
  // The mantissa in [1, 2); a subnormal's is scaled up exactly (in two steps to stay finite).
  const mantissa = biased === 0 ? a * 2 ** 1022 * 2 ** (-binExp - 1022) : bitsView.getFloat64(0);
  let decExp = Math.floor((mantissa - 1.5) * 0.289529654 + 0.176091259 + binExp * 0.301029995663981);
  const B5 = Math.max(0, -decExp);
  let B2 = B5 + nTinyBits + binExp;
  const S5 = Math.max(0, decExp);
  let S2 = S5 + nTinyBits;
  let M2 = B2 - nSignificantBits;
  B2 -= nFractBits - 1;
  const common = Math.min(B2, S2);
  B2 -= common;
  S2 -= common;
  M2 -= common;
  // A power of two: the lower neighbour is half as far; FloatingDecimal halves M on both sides.
  if (nFractBits === 1) M2 -= 1;
  if (M2 < 0) {
    B2 -= M2;
    S2 -= M2;
    M2 = 0;
  }
  const bBits = nFractBits + B2 + n5Bits(B5);
  const tenSBits = S2 + 1 + n5Bits(S5 + 1);
  // Java does this in int or long arithmetic when the start values fit; sums may then overflow.
  const width = bBits < 32 && tenSBits < 32 ? 32 : bBits < 64 && tenSBits < 64 ? 64 : 0;

  // b < 10·S and m < 100·S in the loop, so b + m cannot overflow when 11·10·S fits.
  const overflowFree = width === 0 || tenSBits <= width - 5;
  if (overflowFree && nFractBits > 1 && a < TWO_53) {
    // Without overflow or the power-of-two rule Java finds the shortest digits in the open
    // half-ulp interval and JS in the closed one: they agree unless JS's digits sit on an end.
    // Below 2^53 an end is a fraction d·10^k (k < 0) only if 5^-k divides d, so at least 16
    // digits. One digit is Java's only in F-form.
    const shortest = a.toExponential();
    const e = shortest.indexOf('e');
    const digits = e === 1 ? shortest[0]! : shortest[0]! + shortest.slice(2, e);
    const exp = Number(shortest.slice(e + 1)) + 1;
    const k = exp - digits.length;
    if ((digits.length > 1 || (compat && exp > -2 && exp < 9)) && (digits.length <= 15 || k >= 0 || BigInt(digits) % pow5(-k) !== 0n)) {
      return { digits, exp };
    }
  }

  const wrap = width === 0 ? (v: bigint) => v : (v: bigint) => BigInt.asIntN(width, v);
  bitsView.setFloat64(0, a);
  const fract = (bitsView.getBigUint64(0) & 0xfffffffffffffn) | (biased === 0 ? 0n : 1n << 52n);
  // The odd part of the significand (a subnormal's raw fraction was never shifted up).
  const odd = fract >> BigInt(biased === 0 ? tailZeros - (53 - nSignificantBits) : tailZeros);
  let b = (odd * pow5(B5)) << BigInt(B2);
  const s = pow5(S5) << BigInt(S2);
  let m = pow5(B5) << BigInt(M2);
  const tens = s * 10n;
  let digits = '';
  let q = b / s;
  b = 10n * (b % s);
  m *= 10n;
  let low = b < m;
  let high = wrap(b + m) > tens;
  if (q === 0n && !high) decExp--;
  else digits += q;
  // Java wants a digit after the point in E-form, so one digit never ends the loop there.
  if (!compat || decExp < -3 || decExp >= 8) low = high = false;
  while (!low && !high) {
    q = b / s;
    b = 10n * (b % s);
    m = wrap(m * 10n);
    if (width !== 0 && m <= 0n) low = high = true;
    else {
      low = b < m;
      high = wrap(b + m) > tens;
    }
    digits += q;
  }
  let exp = decExp + 1;
  if (high) {
    const diff = width === 0 ? (low ? 2n * b - tens : 0n) : wrap(wrap(b << 1n) - tens);
    const last = digits.charCodeAt(digits.length - 1) - 48;
    if (!low || diff > 0n || (diff === 0n && (last & 1) === 1)) {
      const up = roundUpLast(digits);
      digits = up.digits;
      exp += up.carry;
    }
  }
  return { digits, exp };
}

/** Digits of an integer text with `extra` dropped low digits, trailing zeros removed. */
function trimmed(text: string, extra: number): Digits {
  let end = text.length;
  while (end > 1 && text.charCodeAt(end - 1) === 48) end--;
  return { digits: text.slice(0, end), exp: text.length + extra };
}

/** Adds one to the last digit; all nines become "1" followed by zeros and the exponent grows. */
function roundUpLast(digits: string): { digits: string; carry: number } {
  let i = digits.length - 1;
  while (i >= 0 && digits[i] === '9') i--;
  if (i < 0) return { digits: '1' + '0'.repeat(digits.length - 1), carry: 1 };
  return { digits: digits.slice(0, i) + String.fromCharCode(digits.charCodeAt(i) + 1) + '0'.repeat(digits.length - 1 - i), carry: 0 };
}

/** Java's Double.toString. */
export function javaDoubleToString(x: number): string {
  if (x !== x) return 'NaN';
  if (x === Infinity) return 'Infinity';
  if (x === -Infinity) return '-Infinity';
  const sign = x < 0 || Object.is(x, -0) ? '-' : '';
  if (x === 0) return sign + '0.0';
  const { digits, exp } = javaDigits(Math.abs(x), true);
  const n = digits.length;
  if (exp > 0 && exp < 8) {
    if (n <= exp) return sign + digits + '0'.repeat(exp - n) + '.0';
    return sign + digits.slice(0, exp) + '.' + digits.slice(exp);
  }
  if (exp <= 0 && exp > -3) return sign + '0.' + '0'.repeat(-exp) + digits;
  return sign + digits[0] + '.' + (n > 1 ? digits.slice(1) : '0') + 'E' + (exp - 1);
}

// ---------------------------------------------------------------------------------------------
// Precision (FormattedFloatingDecimal)

/** Rounds half-up to `keep` leading digits (none kept when keep < 0 or all when ≥ length: no-op). */
function applyPrecision(d: Digits, keep: number): Digits {
  const { digits, exp } = d;
  if (keep >= digits.length || keep < 0) return d;
  if (keep === 0) return digits.charCodeAt(0) >= 53 ? { digits: '1', exp: exp + 1 } : { digits: '0', exp };
  const head = digits.slice(0, keep);
  if (digits.charCodeAt(keep) < 53) return { digits: head, exp };
  const up = roundUpLast(head);
  return { digits: up.digits, exp: exp + up.carry };
}

/** Fixed notation with exactly `prec` decimals of a non-negative finite value. */
function fixedSlow(a: number, prec: number): string {
  const d = javaDigits(a, false);
  const { digits, exp } = applyPrecision(d, d.exp + prec);
  let int: string;
  let frac: string;
  if (exp > 0) {
    int = digits.length < exp ? digits + '0'.repeat(exp - digits.length) : digits.slice(0, exp);
    frac = digits.slice(exp, exp + prec);
  } else {
    int = '0';
    frac = ('0'.repeat(Math.min(-exp, prec)) + digits).slice(0, prec);
  }
  frac = frac.padEnd(prec, '0');
  return prec > 0 ? int + '.' + frac : int;
}

const POW10 = [1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15];
const ZEROS = POW10.map((_, i) => '0'.repeat(i));

/**
 * Fixed notation of a finite value, '-' included for negatives and -0. Java rounds its digits
 * half-up; those lie within half an ulp of the value, so unless the scaled value is that close
 * to a rounding tie, rounding the binary value to nearest (in doubles) gives the same integer.
 */
export function javaFixed(x: number, prec: number): string {
  const neg = x < 0 || (x === 0 && 1 / x < 0);
  const a = neg ? -x : x;
  if (prec < POW10.length) {
    const p10 = POW10[prec]!;
    const scaled = a * p10;
    const floor = Math.floor(scaled);
    const off = scaled - floor - 0.5;
    if (scaled < TWO_53 && (off > 0 ? off : -off) > scaled * 4.5e-16) {
      const n = off > 0 ? floor + 1 : floor;
      const int = Math.floor(n / p10);
      if (prec === 0) return neg ? '-' + int : '' + int;
      const frac = '' + (n - int * p10);
      return (neg ? '-' : '') + int + '.' + ZEROS[prec - frac.length] + frac;
    }
  }
  return (neg ? '-' : '') + fixedSlow(a, prec);
}

/** d.ddd and the exponent text (sign and at least two digits) of a non-negative finite value. */
function scientific(a: number, prec: number): [string, string] {
  if (a === 0) return [prec > 0 ? '0.' + '0'.repeat(prec) : '0', '+00'];
  const { digits, exp } = applyPrecision(javaDigits(a, false), prec + 1);
  const frac = digits.slice(1, prec + 1).padEnd(prec, '0');
  const e = exp - 1;
  return [prec > 0 ? digits[0] + '.' + frac : digits[0]!, (e < 0 ? '-' : '+') + String(Math.abs(e)).padStart(2, '0')];
}

// ---------------------------------------------------------------------------------------------
// Format strings (java.util.Formatter)

interface Spec {
  readonly text: string;
  readonly flags: string;
  readonly width: number;
  readonly precision: number;
  /** the conversion, lower case; for %t/%T the date-time suffix */
  readonly conversion: string;
  readonly date: boolean;
  readonly upper: boolean;
}

type Piece = string | Spec;

// Java's specifier syntax: %[index$][flags][width][.precision][t]conversion
const SPEC = /%(\d+\$|<)?([-#+ 0,(]*)(\d+)?(\.\d+)?([tT])?(.)?/y;
const DATE_SUFFIXES = 'HIklMSLNpzZsQBbhAaCYyjmdeRTrDFc';
const CONVERSIONS = 'sSbBdfeEgGtT%n';
const JAVA_UNSUPPORTED = 'hHcCoxXaA';

function parse(format: string): Piece[] {
  const pieces: Piece[] = [];
  let literal = '';
  let ordinary = 0;
  let last = 0;
  let i = 0;
  while (i < format.length) {
    const pc = format.indexOf('%', i);
    if (pc < 0) {
      literal += format.slice(i);
      break;
    }
    literal += format.slice(i, pc);
    SPEC.lastIndex = pc;
    const m = SPEC.exec(format)!;
    const [text, idx, flags = '', w, p, t, c] = m;
    i = pc + text.length;
    const fail = (ex: string, detail: string): never => {
      throw new JavaFormatError(ex, detail, format);
    };
    if (c === undefined) fail('UnknownFormatConversionException', `Conversion = '${t ?? '%'}'`);
    if (t !== undefined && !DATE_SUFFIXES.includes(c!)) fail('UnknownFormatConversionException', `Conversion = '${t}${c}'`);
    const conv = t !== undefined ? t : c!;
    if (!CONVERSIONS.includes(conv)) {
      if (JAVA_UNSUPPORTED.includes(conv)) fail('UnsupportedConversion', `'${conv}' is valid Java but not supported by osk-web`);
      fail('UnknownFormatConversionException', `Conversion = '${conv}'`);
    }
    for (let k = 0; k < flags.length; k++) if (flags.indexOf(flags[k]!) !== k) fail('DuplicateFormatFlagsException', `Flags = '${flags[k]}'`);
    const width = w === undefined ? -1 : Number(w);
    const precision = p === undefined ? -1 : Number(p.slice(1));
    const lower = conv.toLowerCase();
    const spec: Spec = { text, flags, width, precision, conversion: t !== undefined ? c! : lower, date: t !== undefined, upper: conv !== lower };
    checkFlags(spec, t !== undefined ? 't' : lower, fail);
    if (lower === '%' || lower === 'n') {
      literal += lower === 'n' ? '\n' : pad(spec, '%');
      continue;
    }
    // Only one argument exists: every specifier must refer to argument 1.
    let index: number;
    if (idx === '<') index = last;
    else if (idx !== undefined) index = Number(idx.slice(0, -1));
    else index = ++ordinary;
    if (idx !== undefined && idx !== '<' && index === 0) fail('IllegalFormatArgumentIndexException', 'Illegal format argument index = 0');
    if (index !== 1) fail('MissingFormatArgumentException', `Format specifier '${text}'`);
    last = index;
    if (literal) pieces.push(literal);
    literal = '';
    pieces.push(spec);
  }
  if (literal) pieces.push(literal);
  return pieces;
}

/** Java's checks of flags, width and precision per conversion class (FormatSpecifier). */
function checkFlags(s: Spec, kind: string, fail: (ex: string, detail: string) => never): void {
  const bad = (allowed: string) => {
    for (const f of s.flags) if (!allowed.includes(f)) fail('FormatFlagsConversionMismatchException', `Conversion = ${kind === 't' ? s.conversion : kind}, Flags = ${f}`);
  };
  const needWidth = (flags: string) => {
    for (const f of flags) if (s.flags.includes(f) && s.width === -1) fail('MissingFormatWidthException', s.text);
  };
  const noPrecision = () => {
    if (s.precision !== -1) fail('IllegalFormatPrecisionException', String(s.precision));
  };
  const numeric = () => {
    needWidth('-0');
    if ((s.flags.includes('+') && s.flags.includes(' ')) || (s.flags.includes('-') && s.flags.includes('0'))) fail('IllegalFormatFlagsException', `Flags = '${s.flags}'`);
  };
  switch (kind) {
    case 's':
    case 'b':
      // '#' needs a java.util.Formattable argument, which no OSK variable is.
      bad('-');
      needWidth('-');
      return;
    case 't':
      noPrecision();
      bad('-');
      needWidth('-');
      return;
    case 'd':
      numeric();
      noPrecision();
      bad('-+ 0,(');
      return;
    case 'e':
      numeric();
      bad('-#+ 0(');
      return;
    case 'g':
      numeric();
      bad('-+ 0,(');
      return;
    case 'f':
      numeric();
      return;
    case '%':
      noPrecision();
      if (s.flags !== '' && s.flags !== '-') fail('IllegalFormatFlagsException', `Flags = '${s.flags}'`);
      needWidth('-');
      return;
    default: // 'n'
      noPrecision();
      if (s.width !== -1) fail('IllegalFormatWidthException', String(s.width));
      if (s.flags !== '') fail('IllegalFormatFlagsException', `Flags = '${s.flags}'`);
  }
}

function pad(s: Spec, text: string): string {
  if (text.length >= s.width) return text;
  return s.flags.includes('-') ? text.padEnd(s.width, ' ') : text.padStart(s.width, ' ');
}

/** Sign, grouping, zero padding and parentheses around a magnitude text "123.45" (Formatter.localizedMagnitude). */
function signed(s: Spec, neg: boolean, magnitude: string, suffix = ''): string {
  const f = s.flags;
  const paren = neg && f.includes('(');
  let lead = neg ? (paren ? '(' : '-') : f.includes('+') ? '+' : f.includes(' ') ? ' ' : '';
  let mag = magnitude;
  if (f.includes(',')) {
    const dot = mag.indexOf('.');
    const end = dot < 0 ? mag.length : dot;
    mag = mag.slice(0, end).replace(/\B(?=(\d{3})+$)/g, ',') + mag.slice(end);
  }
  if (f.includes('0')) {
    const room = s.width - (paren ? 1 : 0) - suffix.length - lead.length;
    if (mag.length < room) mag = '0'.repeat(room - mag.length) + mag;
  }
  lead += mag + suffix;
  return paren ? lead + ')' : lead;
}

function formatDouble(s: Spec, x: number): string {
  if (x !== x) return s.upper ? 'NAN' : 'NaN';
  const neg = x < 0 || Object.is(x, -0);
  const a = Math.abs(x);
  if (a === Infinity) return signed({ ...s, flags: s.flags.replace(/[0,]/g, '') }, neg, s.upper ? 'INFINITY' : 'Infinity');
  const prec = s.precision === -1 ? 6 : s.precision;
  const hash = s.flags.includes('#');
  switch (s.conversion) {
    case 'f': {
      const mag = javaFixed(a, prec);
      return signed(s, neg, hash && prec === 0 ? mag + '.' : mag);
    }
    case 'e': {
      const [mant, e] = scientific(a, prec);
      return signed(s, neg, hash && prec === 0 ? mant + '.' : mant, (s.upper ? 'E' : 'e') + e);
    }
    default: {
      // %g: prec significant digits; decimal when 1e-4 ≤ rounded < 10^prec, else scientific.
      const p = prec === 0 ? 1 : prec;
      const e = a === 0 ? 1 : applyPrecision(javaDigits(a, false), p).exp;
      if (a === 0 || (e >= -3 && e <= p)) return signed(s, neg, javaFixed(a, p - e));
      const [mant, ex] = scientific(a, p - 1);
      return signed(s, neg, mant, (s.upper ? 'E' : 'e') + ex);
    }
  }
}

const MONTHS = ['January', 'February', 'March', 'April', 'May', 'June', 'July', 'August', 'September', 'October', 'November', 'December'];
const DAYS = ['Sunday', 'Monday', 'Tuesday', 'Wednesday', 'Thursday', 'Friday', 'Saturday'];
const two = (n: number) => (n < 10 ? '0' + n : String(n));
const three = (n: number) => (n < 10 ? '00' + n : n < 100 ? '0' + n : String(n));

/** One %t conversion of epoch milliseconds in UTC. */
function formatDate(c: string, d: Date): string {
  const ms = d.getTime();
  const hour = d.getUTCHours();
  const h12 = hour % 12 === 0 ? 12 : hour % 12;
  const year = d.getUTCFullYear();
  switch (c) {
    case 'H': return two(hour);
    case 'I': return two(h12);
    case 'k': return String(hour);
    case 'l': return String(h12);
    case 'M': return two(d.getUTCMinutes());
    case 'S': return two(d.getUTCSeconds());
    case 'L': return three(d.getUTCMilliseconds());
    case 'N': return three(d.getUTCMilliseconds()) + '000000';
    case 'p': return hour < 12 ? 'am' : 'pm';
    case 'z': return '+0000';
    case 'Z': return 'UTC';
    case 's': return String(Math.trunc(ms / 1000));
    case 'Q': return String(ms);
    case 'B': return MONTHS[d.getUTCMonth()]!;
    case 'b':
    case 'h': return MONTHS[d.getUTCMonth()]!.slice(0, 3);
    case 'A': return DAYS[d.getUTCDay()]!;
    case 'a': return DAYS[d.getUTCDay()]!.slice(0, 3);
    case 'C': return two(Math.floor(year / 100));
    case 'Y': return String(year).padStart(4, '0');
    case 'y': return two(year % 100);
    case 'j': return three(Math.floor((ms - Date.UTC(year, 0, 1)) / 86400000) + 1);
    case 'm': return two(d.getUTCMonth() + 1);
    case 'd': return two(d.getUTCDate());
    case 'e': return String(d.getUTCDate());
    case 'R': return formatDate('H', d) + ':' + formatDate('M', d);
    case 'T': return formatDate('R', d) + ':' + formatDate('S', d);
    case 'r': return formatDate('I', d) + ':' + formatDate('M', d) + ':' + formatDate('S', d) + ' ' + formatDate('p', d).toUpperCase();
    case 'D': return formatDate('m', d) + '/' + formatDate('d', d) + '/' + formatDate('y', d);
    case 'F': return formatDate('Y', d) + '-' + formatDate('m', d) + '-' + formatDate('d', d);
    default: // 'c'
      return `${formatDate('a', d)} ${formatDate('b', d)} ${formatDate('d', d)} ${formatDate('T', d)} UTC ${formatDate('Y', d)}`;
  }
}

/** Which Java types a conversion accepts (s and b take any). */
function accepts(s: Spec, type: JavaType): boolean {
  if (s.date) return type === 'long';
  switch (s.conversion) {
    case 's':
    case 'b':
      return true;
    case 'd':
      return type === 'int' || type === 'long';
    default: // f e g
      return type === 'double';
  }
}

function formatOne(s: Spec, v: JavaValue, type: JavaType): string {
  const c = s.conversion;
  let text: string;
  if (c === 'b') text = v === null ? 'false' : type === 'boolean' ? String(v) : 'true';
  else if (v === null) text = 'null';
  else if (s.date) {
    const date = formatDate(c, new Date(v as number));
    return pad(s, s.upper ? date.toUpperCase() : date);
  } else if (c === 's') text = type === 'double' ? javaDoubleToString(v as number) : String(v);
  else if (c === 'd') return pad(s, signed(s, (v as number) < 0, String(Math.abs(v as number))));
  else return pad(s, formatDouble(s, v as number));
  // Java prints a null argument like a string, whatever the conversion.
  if (s.precision !== -1) text = text.slice(0, s.precision);
  return pad(s, s.upper ? text.toUpperCase() : text);
}

export type JavaFormatter = (value: JavaValue) => string;

/**
 * Compiles a format for one argument of a Java type. Syntax errors throw at once; a conversion
 * that does not fit the type throws when a non-null value is formatted (as Java does).
 */
export function compileJavaFormat(format: string, type: JavaType): JavaFormatter {
  const pieces = parse(format);
  const mismatch = pieces.find((p): p is Spec => typeof p !== 'string' && !accepts(p, type));
  if (mismatch) {
    const err = new JavaFormatError('IllegalFormatConversionException', `${mismatch.conversion} != ${BOXED[type]}`, format);
    return (v) => {
      if (v !== null) throw err;
      return pieces.map((p) => (typeof p === 'string' ? p : formatOne(p, null, type))).join('');
    };
  }
  if (format === MISSION_TIME_FORMAT && type === 'long') return (v) => (v === null ? 'nullTnull:null:null.null' : formatDateTimeMs(v as number));
  if (pieces.length === 1 && typeof pieces[0] !== 'string') {
    const s = pieces[0]!;
    // The hot path of OSK tables: %W.Pf without flags.
    if (s.conversion === 'f' && s.flags === '' && type === 'double') {
      const prec = s.precision === -1 ? 6 : s.precision;
      return (v) => {
        const x = v as number;
        const text = x === x && x - x === 0 ? javaFixed(x, prec) : v === null ? 'null' : formatDouble(s, x);
        return text.length >= s.width ? text : text.padStart(s.width, ' ');
      };
    }
    return (v) => formatOne(s, v, type);
  }
  if (pieces.length === 1) {
    const text = pieces[0] as string;
    return () => text;
  }
  return (v) => {
    let out = '';
    for (const p of pieces) out += typeof p === 'string' ? p : formatOne(p, v, type);
    return out;
  };
}

/** Throws JavaFormatError when Java would reject `format` for a value of `type`. */
export function checkJavaFormat(format: string, type: JavaType): void {
  const pieces = parse(format);
  for (const p of pieces) {
    if (typeof p !== 'string' && !accepts(p, type)) throw new JavaFormatError('IllegalFormatConversionException', `${p.conversion} != ${BOXED[type]}`, format);
  }
}

const compiled = new Map<string, JavaFormatter>();

/** String.format(Locale.ENGLISH, format, value) for a value of the given Java type. */
export function javaFormat(format: string, value: JavaValue, type: JavaType): string {
  const key = type + '\u0000' + format;
  let f = compiled.get(key);
  if (!f) compiled.set(key, (f = compileJavaFormat(format, type)));
  return f(value);
}

/** OSK's date-time format (mission time column, wall-clock lines). */
export const MISSION_TIME_FORMAT = '%1$tFT%1$tH:%1$tM:%1$tS.%1$tL';
let cachedDay = NaN;
let cachedDayText = '';

/** MISSION_TIME_FORMAT of epoch ms: yyyy-MM-ddTHH:mm:ss.SSS in UTC. Rows share a day, so it is cached. */
export function formatDateTimeMs(ms: number): string {
  const day = Math.floor(ms / 86400000);
  if (day !== cachedDay) {
    cachedDay = day;
    cachedDayText = formatDate('F', new Date(day * 86400000)) + 'T';
  }
  let t = ms - day * 86400000;
  const h = Math.floor(t / 3600000);
  t -= h * 3600000;
  const m = Math.floor(t / 60000);
  t -= m * 60000;
  const sec = Math.floor(t / 1000);
  return cachedDayText + two(h) + ':' + two(m) + ':' + two(sec) + '.' + three(t - sec * 1000);
}
