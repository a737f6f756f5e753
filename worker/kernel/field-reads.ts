/**
 * Reads of named fields of many objects, compiled per list of names: `targets[i][key_i]` written
 * out with constant keys keeps each read monomorphic, so V8 reads a double field without boxing
 * it (a loop over `target[variable]` is megamorphic and allocates a heap number per double).
 */

/** One field of one object. */
export interface FieldRef {
  readonly target: object;
  readonly variable: string;
}

type Compiled<F> = { readonly fn: F };

/** Compiled functions by their source: runs of the same input (a sweep) share warm code. */
const cache = new Map<string, Compiled<unknown>>();
const CACHE_LIMIT = 64;

function compile<F>(params: readonly string[], body: string): F {
  const src = `${params.join(',')}\n${body}`;
  let hit = cache.get(src) as Compiled<F> | undefined;
  if (!hit) {
    if (cache.size >= CACHE_LIMIT) cache.clear();
    hit = { fn: new Function(...params, body) as F };
    cache.set(src, hit);
  }
  return hit.fn;
}

const key = (variable: string) => JSON.stringify(variable);

/** Writes each field as a frame number into `out`: numbers as they are, booleans 0/1, anything else NaN. */
export function compileFrameReader(fields: readonly FieldRef[]): (out: Float64Array) => void {
  const body = fields.map((f, i) => `v = t[${i}][${key(f.variable)}]; out[${i}] = typeof v === 'number' ? v : typeof v === 'boolean' ? (v ? 1 : 0) : NaN;`);
  const read = compile<(t: readonly object[], out: Float64Array) => void>(['t', 'out'], `let v;\n${body.join('\n')}`);
  const targets = fields.map((f) => f.target);
  return (out) => read(targets, out);
}

/** The index of the first field that is not a finite number, or -1. */
export function compileFiniteCheck(fields: readonly FieldRef[]): () => number {
  const body = fields.map((f, i) => `if (!Number.isFinite(t[${i}][${key(f.variable)}])) return ${i};`);
  const check = compile<(t: readonly object[]) => number>(['t'], `${body.join('\n')}\nreturn -1;`);
  const targets = fields.map((f) => f.target);
  return () => check(targets);
}
