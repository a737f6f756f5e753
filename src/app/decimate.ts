/**
 * Per-pixel min/max decimation for the plots. The input follows uPlot's data contract (x
 * ascending, one array per series); the output does too. For each pixel-wide bucket of x, every
 * series keeps its smallest and largest value in the order they occurred, so a long run keeps
 * its spikes and its envelope instead of losing samples at random.
 */

/**
 * uPlot's aligned data: x, then one array per series. A series that has gaps comes as an array
 * with null for each (uPlot's gap); the others, and x, are views into the decimator's buffers.
 */
export type PlotData = [Float64Array, ...(Float64Array | (number | null)[])[]];

export interface DecimateOptions {
  /** The visible x range; samples outside it are decimated coarsely (kept for zoom reset). */
  readonly lo: number;
  readonly hi: number;
  /** Buckets across the visible range (the plot width in pixels). */
  readonly buckets: number;
  /** Buckets for each side outside the visible range. */
  readonly outsideBuckets?: number;
  /**
   * Changes whenever rows already given change or move (not when rows are appended). With it,
   * the decimator keeps each series' min and max per block of rows from run to run, so a run
   * costs O(rows / BLOCK + buckets · BLOCK) instead of O(rows).
   */
  readonly rowsKey?: number;
}

/** Rows per block of the kept min/max summaries. */
const BLOCK = 16;

/** Per block of BLOCK rows, the index of its first minimum and first maximum (−1: all NaN). */
interface Summary {
  key: number;
  blocks: number;
  min: Int32Array;
  max: Int32Array;
}

/**
 * Decimates into buffers it keeps: a plot redrawn 20 times a second allocates nothing new
 * (unless a series has gaps, or the plot grew wider). The result is valid until the next run.
 */
export class Decimator {
  private x = new Float64Array(0);
  private y: Float64Array[] = [];
  private gaps: boolean[] = [];
  private n = 0;
  private readonly out: PlotData = [new Float64Array(0)];
  private readonly summaries: Summary[] = [];
  private summarised = false;

  /** x and the series share the index space [0, length). */
  run(x: ArrayLike<number>, ys: readonly ArrayLike<number>[], length: number, opts: DecimateOptions): PlotData {
    const outside = opts.outsideBuckets ?? 64;
    const buckets = Math.max(1, opts.buckets);
    this.reserve(2 * (buckets + 2 * outside), ys.length);
    this.n = 0;
    this.gaps.fill(false);
    this.summarised = opts.rowsKey !== undefined;
    if (this.summarised) ys.forEach((y, s) => this.summarise(s, y, length, opts.rowsKey!));
    if (length > 0) {
      const iLo = lowerBound(x, length, opts.lo);
      const iHi = upperBound(x, length, opts.hi);
      this.appendRange(x, ys, 0, iLo, outside);
      this.appendRange(x, ys, iLo, iHi, buckets);
      this.appendRange(x, ys, iHi, length, outside);
    }
    const out = this.out;
    out.length = 1 + ys.length;
    out[0] = this.view(out[0], this.x);
    for (let s = 0; s < ys.length; s++) {
      const y = this.y[s]!.subarray(0, this.n);
      out[s + 1] = this.gaps[s] ? Array.from(y, (v) => (Number.isNaN(v) ? null : v)) : this.view(out[s + 1], this.y[s]!);
    }
    return out;
  }

  /** The first n values of `buffer`: the previous view again when it still is that. */
  private view(previous: PlotData[number] | undefined, buffer: Float64Array): Float64Array {
    return previous instanceof Float64Array && previous.buffer === buffer.buffer && previous.length === this.n ? previous : buffer.subarray(0, this.n);
  }

  private reserve(points: number, series: number): void {
    if (this.x.length < points) {
      this.x = new Float64Array(points);
      this.y = [];
    }
    while (this.y.length < series) this.y.push(new Float64Array(this.x.length));
    while (this.gaps.length < series) this.gaps.push(false);
  }

  /** Appends samples [from, to) in at most 2·buckets points. */
  private appendRange(x: ArrayLike<number>, ys: readonly ArrayLike<number>[], from: number, to: number, buckets: number): void {
    if (to <= from) return;
    if (to - from <= 2 * buckets) {
      for (let i = from; i < to; i++) this.pushSample(x, ys, i);
      return;
    }
    const x0 = x[from]!;
    const span = x[to - 1]! - x0 || 1;
    let start = from;
    while (start < to) {
      const bucket = Math.min(buckets - 1, Math.floor(((x[start]! - x0) / span) * buckets));
      const edge = x0 + ((bucket + 1) / buckets) * span;
      const end = bucket === buckets - 1 ? to : Math.max(start + 1, searchFrom(x, start + 1, to, edge));
      this.appendBucket(x, ys, start, end);
      start = end;
    }
  }

  /** One bucket [from, to): two points at its first and last x, per series min and max in order. */
  private appendBucket(x: ArrayLike<number>, ys: readonly ArrayLike<number>[], from: number, to: number): void {
    if (to - from <= 2) {
      for (let i = from; i < to; i++) this.pushSample(x, ys, i);
      return;
    }
    const at = this.n;
    this.x[at] = x[from]!;
    this.x[at + 1] = x[to - 1]!;
    for (let s = 0; s < ys.length; s++) {
      const y = ys[s]!;
      this.iMin = this.iMax = -1;
      const sum = this.summarised ? this.summaries[s]! : undefined;
      // Whole summarised blocks inside [from, to) are read from the summary, the rest row by row.
      const b0 = Math.ceil(from / BLOCK);
      const b1 = sum ? Math.min(sum.blocks, Math.floor(to / BLOCK)) : b0;
      if (b1 - b0 >= 2) {
        this.scan(y, from, b0 * BLOCK);
        for (let b = b0; b < b1; b++) {
          this.consider(y, sum!.min[b]!);
          this.consider(y, sum!.max[b]!);
        }
        this.scan(y, b1 * BLOCK, to);
      } else this.scan(y, from, to);
      const iMin = this.iMin;
      const iMax = this.iMax;
      const out = this.y[s]!;
      if (iMin < 0) {
        out[at] = out[at + 1] = NaN;
        this.gaps[s] = true;
      } else {
        out[at] = y[Math.min(iMin, iMax)]!;
        out[at + 1] = y[Math.max(iMin, iMax)]!;
      }
    }
    this.n += 2;
  }

  private iMin = -1;
  private iMax = -1;

  /** Extends the current bucket's first minimum and maximum (iMin, iMax) over rows [from, to). */
  private scan(y: ArrayLike<number>, from: number, to: number): void {
    for (let i = from; i < to; i++) this.consider(y, i);
  }

  private consider(y: ArrayLike<number>, i: number): void {
    if (i < 0) return;
    const v = y[i]!;
    if (Number.isNaN(v)) return;
    if (this.iMin < 0 || v < y[this.iMin]!) this.iMin = i;
    if (this.iMax < 0 || v > y[this.iMax]!) this.iMax = i;
  }

  /** Brings series s's block summary up to the complete blocks of [0, length). */
  private summarise(s: number, y: ArrayLike<number>, length: number, key: number): void {
    let sum = this.summaries[s];
    if (!sum) sum = this.summaries[s] = { key, blocks: 0, min: new Int32Array(1024), max: new Int32Array(1024) };
    if (sum.key !== key) {
      sum.key = key;
      sum.blocks = 0;
    }
    // The last row may still be replaced (telemetry-store.ts: the provisional row): not summarised.
    const blocks = Math.floor((length - 1) / BLOCK);
    if (blocks > sum.min.length) {
      const grow = (a: Int32Array) => {
        const b = new Int32Array(Math.max(blocks, 2 * a.length));
        b.set(a);
        return b;
      };
      sum.min = grow(sum.min);
      sum.max = grow(sum.max);
    }
    for (let b = sum.blocks; b < blocks; b++) {
      this.iMin = this.iMax = -1;
      this.scan(y, b * BLOCK, (b + 1) * BLOCK);
      sum.min[b] = this.iMin;
      sum.max[b] = this.iMax;
    }
    sum.blocks = Math.max(sum.blocks, blocks);
  }

  private pushSample(x: ArrayLike<number>, ys: readonly ArrayLike<number>[], i: number): void {
    const at = this.n++;
    this.x[at] = x[i]!;
    for (let s = 0; s < ys.length; s++) {
      const v = ys[s]![i]!;
      this.y[s]![at] = v;
      if (Number.isNaN(v)) this.gaps[s] = true;
    }
  }
}

/** First index with x[i] >= v. */
export function lowerBound(x: ArrayLike<number>, length: number, v: number): number {
  return searchFrom(x, 0, length, v);
}

/** First index in [from, to) with x[i] >= v (to if none). */
function searchFrom(x: ArrayLike<number>, from: number, to: number, v: number): number {
  let lo = from;
  let hi = to;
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
