/**
 * Reader for the STK `.grv` gravity-field format as JAT's GravityModel.readGrvFile reads it:
 * header lines `Degree`, `Order`, `Gm`, `RefDistance`, `Normalized` (keyword first, value last,
 * separated by whitespace), then `n m C S` lines between `BEGIN Coefficients` and
 * `END Coefficients`. Values are returned as written in the file; what JAT does with them
 * (de-normalisation, its +1 offsets) lives in jat-gravity.ts.
 */

export interface GrvCoefficient {
  readonly n: number;
  readonly m: number;
  readonly c: number;
  readonly s: number;
}

export interface GrvFile {
  /** Maximum degree (the `Degree` line). */
  readonly degree: number;
  /** Maximum order (the `Order` line). */
  readonly order: number;
  /** Gravitational parameter [m³/s²] as written. */
  readonly gm: number;
  /** Reference radius [m] as written. */
  readonly refDistance: number;
  /** `Normalized Yes`: coefficients are fully normalised. */
  readonly normalized: boolean;
  readonly coefficients: readonly GrvCoefficient[];
}

const INTEGER_SYNTAX = '[+-]?\\d+';
const DECIMAL_SYNTAX = '[+-]?(?:\\d+\\.?\\d*|\\.\\d+)(?:[eE][+-]?\\d+)?';
const INTEGER = new RegExp(`^${INTEGER_SYNTAX}$`);
const DECIMAL = new RegExp(`^${DECIMAL_SYNTAX}$`);
/**
 * A coefficient line whose four space-separated tokens are INTEGER, INTEGER, DECIMAL, DECIMAL:
 * read with one match (a fresh process reads all 2553 lines of JGM3 in V8's interpreter).
 * Every other line takes the token-by-token checks.
 */
const COEFFICIENT_LINE = new RegExp(`^ *(${INTEGER_SYNTAX}) +(${INTEGER_SYNTAX}) +(${DECIMAL_SYNTAX}) +(${DECIMAL_SYNTAX}) *$`);

function parseInteger(text: string | undefined, what: string, source: string): number {
  if (text === undefined || !INTEGER.test(text)) throw new Error(`${source}: ${what} "${text ?? ''}" is not an integer`);
  return Number(text);
}

function parseDecimal(text: string | undefined, what: string, source: string): number {
  if (text === undefined || !DECIMAL.test(text)) throw new Error(`${source}: ${what} "${text ?? ''}" is not a number`);
  return Number(text);
}

/** Java's String.split("\\s"): one whitespace character per separator, trailing empties dropped. */
function splitHeader(line: string): string[] {
  const parts = line.split(/\s/);
  while (parts.length > 1 && parts[parts.length - 1] === '') parts.pop();
  return parts;
}

export function parseGrv(text: string, source = 'gravity file'): GrvFile {
  const lines = text.split(/\r\n|\r|\n/);
  let i = 0;
  let degree: number | undefined;
  let order = 0;
  let gm = 0;
  let refDistance = 0;
  let normalized = false;
  for (; ; i++) {
    const line = lines[i];
    if (line === undefined) throw new Error(`${source}: no "BEGIN Coefficients" line`);
    const parts = splitHeader(line);
    const key = parts[0];
    const value = parts[parts.length - 1];
    if (key === 'Degree') degree = parseInteger(value, 'Degree', source);
    else if (key === 'Order') order = parseInteger(value, 'Order', source);
    else if (key === 'Gm') gm = parseDecimal(value, 'Gm', source);
    else if (key === 'RefDistance') refDistance = parseDecimal(value, 'RefDistance', source);
    else if (key === 'Normalized') normalized = value === 'Yes';
    else if (key === 'BEGIN') break;
  }
  if (degree === undefined) throw new Error(`${source}: size (Degree) of the gravity field not found`);

  const coefficients: GrvCoefficient[] = [];
  for (i++; ; i++) {
    const line = lines[i];
    if (line === undefined) throw new Error(`${source}: no "END Coefficients" line`);
    const fields = COEFFICIENT_LINE.exec(line);
    if (fields) {
      const n = Number(fields[1]);
      const m = Number(fields[2]);
      if (n > degree || m > degree) throw new Error(`${source}: coefficient (${n}, ${m}) exceeds Degree ${degree}`);
      coefficients.push({ n, m, c: Number(fields[3]), s: Number(fields[4]) });
      continue;
    }
    // JAT tokenises coefficient lines on spaces only (tabs stay inside tokens).
    const tokens = line.split(' ').filter((t) => t !== '');
    const first = tokens.length > 0 ? tokens[0] : line.trim();
    if (first === 'END') break;
    if (tokens.length !== 4) continue;
    const n = parseInteger(tokens[0], 'degree index', source);
    const m = parseInteger(tokens[1], 'order index', source);
    if (n > degree || m > degree) throw new Error(`${source}: coefficient (${n}, ${m}) exceeds Degree ${degree}`);
    coefficients.push({
      n,
      m,
      c: parseDecimal(tokens[2], `C(${n},${m})`, source),
      s: parseDecimal(tokens[3], `S(${n},${m})`, source),
    });
  }
  return { degree, order, gm, refDistance, normalized, coefficients };
}
