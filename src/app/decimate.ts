/**
 * Per-pixel min/max decimation for the plots. The input follows uPlot's data contract (x
 * ascending, one array per series); the output does too. For each pixel-wide bucket of x, every
 * series keeps its smallest and largest value in the order they occurred, so a long run keeps
 * its spikes and its envelope instead of losing samples at random.
 */

/** uPlot's aligned data: x, then one array per series (null = gap). */
export type PlotData = [number[], ...(number | null)[][]];

export interface DecimateOptions {
  /** The visible x range; samples outside it are decimated coarsely (kept for zoom reset). */
  readonly lo: number;
  readonly hi: number;
  /** Buckets across the visible range (the plot width in pixels). */
  readonly buckets: number;
  /** Buckets for each side outside the visible range. */
  readonly outsideBuckets?: number;
}

/** x and the series share the index space [0, length). */
export function decimate(
  x: ArrayLike<number>,
  ys: readonly ArrayLike<number>[],
  length: number,
  opts: DecimateOptions,
): PlotData {
  const out: PlotData = [[], ...ys.map(() => [])];
  if (length === 0) return out;
  const iLo = lowerBound(x, length, opts.lo);
  const iHi = upperBound(x, length, opts.hi);
  const outside = opts.outsideBuckets ?? 64;
  appendRange(x, ys, 0, iLo, outside, out);
  appendRange(x, ys, iLo, iHi, Math.max(1, opts.buckets), out);
  appendRange(x, ys, iHi, length, outside, out);
  return out;
}

/** Appends samples [from, to) in at most 2·buckets points. */
function appendRange(
  x: ArrayLike<number>,
  ys: readonly ArrayLike<number>[],
  from: number,
  to: number,
  buckets: number,
  out: PlotData,
): void {
  if (to <= from) return;
  if (to - from <= 2 * buckets) {
    for (let i = from; i < to; i++) pushSample(x, ys, i, out);
    return;
  }
  const x0 = x[from]!;
  const span = x[to - 1]! - x0 || 1;
  let start = from;
  while (start < to) {
    const bucket = Math.min(buckets - 1, Math.floor(((x[start]! - x0) / span) * buckets));
    const edge = x0 + ((bucket + 1) / buckets) * span;
    let end = start + 1;
    while (end < to && (x[end]! < edge || bucket === buckets - 1)) end++;
    appendBucket(x, ys, start, end, out);
    start = end;
  }
}

/** One bucket [from, to): two points at its first and last x, per series min and max in order. */
function appendBucket(
  x: ArrayLike<number>,
  ys: readonly ArrayLike<number>[],
  from: number,
  to: number,
  out: PlotData,
): void {
  if (to - from <= 2) {
    for (let i = from; i < to; i++) pushSample(x, ys, i, out);
    return;
  }
  out[0].push(x[from]!, x[to - 1]!);
  for (let s = 0; s < ys.length; s++) {
    const y = ys[s]!;
    let iMin = -1;
    let iMax = -1;
    for (let i = from; i < to; i++) {
      const v = y[i]!;
      if (Number.isNaN(v)) continue;
      if (iMin < 0 || v < y[iMin]!) iMin = i;
      if (iMax < 0 || v > y[iMax]!) iMax = i;
    }
    const series = out[s + 1] as (number | null)[];
    if (iMin < 0) series.push(null, null);
    else if (iMin <= iMax) series.push(y[iMin]!, y[iMax]!);
    else series.push(y[iMax]!, y[iMin]!);
  }
}

function pushSample(x: ArrayLike<number>, ys: readonly ArrayLike<number>[], i: number, out: PlotData): void {
  out[0].push(x[i]!);
  for (let s = 0; s < ys.length; s++) {
    const v = ys[s]![i]!;
    (out[s + 1] as (number | null)[]).push(Number.isNaN(v) ? null : v);
  }
}

/** First index with x[i] >= v. */
export function lowerBound(x: ArrayLike<number>, length: number, v: number): number {
  let lo = 0;
  let hi = length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (x[mid]! < v) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** First index with x[i] > v. */
export function upperBound(x: ArrayLike<number>, length: number, v: number): number {
  let lo = 0;
  let hi = length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (x[mid]! <= v) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
