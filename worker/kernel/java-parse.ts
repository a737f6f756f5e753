/**
 * Java-compatible parsing of text values (XML variable values, --set, the `set` command), so a
 * file OSK accepts is accepted here and one OSK rejects is rejected, with Java's messages.
 */

function numberFormatError(text: string): Error {
  return new Error(`For input string: "${text}"`);
}

/** Java String.trim(): strips every char <= U+0020 from both ends. */
function javaTrim(text: string): string {
  let start = 0;
  let end = text.length;
  while (start < end && text.charCodeAt(start) <= 0x20) start++;
  while (end > start && text.charCodeAt(end - 1) <= 0x20) end--;
  return text.slice(start, end);
}

const JAVA_DECIMAL = /^[+-]?(?:NaN|Infinity|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?[fFdD]?)$/;

/**
 * Double.parseDouble: surrounding blanks, a sign, "1.", ".5", exponents, NaN, Infinity and a
 * d/D/f/F suffix are accepted. Hexadecimal floats ("0x1p3") are not supported: OSK files do not
 * use them, and they are rejected like garbage.
 */
export function parseJavaDouble(text: string): number {
  const t = javaTrim(text);
  // Java says "empty String" here rather than For input string.
  if (t === '') throw new Error('empty String');
  if (!JAVA_DECIMAL.test(t)) throw numberFormatError(t);
  if (t.endsWith('NaN')) return NaN;
  if (t.endsWith('Infinity')) return t.startsWith('-') ? -Infinity : Infinity;
  // JS Number() rounds decimal text to the nearest double, as Java does.
  return Number(/[fFdD]$/.test(t) ? t.slice(0, -1) : t);
}

const JAVA_INTEGER = /^[+-]?\d+$/;

function parseJavaIntegral(text: string, min: bigint, max: bigint): number {
  if (!JAVA_INTEGER.test(text)) throw numberFormatError(text);
  const value = BigInt(text);
  if (value < min || value > max) throw numberFormatError(text);
  return Number(value);
}

/** Integer.parseInt: optional sign and ASCII digits only (no blanks), within 32-bit range. */
export function parseJavaInt(text: string): number {
  return parseJavaIntegral(text, -(2n ** 31n), 2n ** 31n - 1n);
}

/** Long.parseLong: as parseJavaInt, 64-bit range (values beyond 2^53 lose precision as JS numbers). */
export function parseJavaLong(text: string): number {
  return parseJavaIntegral(text, -(2n ** 63n), 2n ** 63n - 1n);
}

/** OSK's Manipulator for boolean fields: exactly "true" or "false", any case, no blanks. */
export function parseJavaBoolean(text: string): boolean {
  const lower = text.toLowerCase();
  if (lower === 'true') return true;
  if (lower === 'false') return false;
  throw new Error(
    `The argument "${text}" for the boolean field is illegal! The only legal values are "true" and "false".`,
  );
}
