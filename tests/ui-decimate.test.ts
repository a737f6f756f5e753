import { describe, expect, it } from 'vitest';
import { Decimator, lowerBound, upperBound, type DecimateOptions } from '../src/app/decimate.js';

const ramp = (n: number, f: (i: number) => number) => Float64Array.from({ length: n }, (_, i) => f(i));
/** The decimated data as plain arrays (the decimator hands out views into its buffers). */
const decimate = (x: ArrayLike<number>, ys: ArrayLike<number>[], n: number, opts: DecimateOptions) => new Decimator().run(x, ys, n, opts).map((a) => Array.from(a));

describe('per-pixel min/max decimation', () => {
  it('passes short series through unchanged, NaN as gaps', () => {
    const x = ramp(5, (i) => i);
    const y = Float64Array.from([1, NaN, 3, 4, 5]);
    expect(decimate(x, [y], 5, { lo: 0, hi: 4, buckets: 10 })).toEqual([[0, 1, 2, 3, 4], [1, null, 3, 4, 5]]);
  });

  it('keeps every spike of a long series within 2 points per pixel', () => {
    const n = 100_000;
    const x = ramp(n, (i) => i);
    const y = ramp(n, (i) => (i % 9973 === 0 ? 1000 + i : Math.sin(i / 50)));
    const [dx, dy] = decimate(x, [y], n, { lo: 0, hi: n - 1, buckets: 200 });
    expect(dx.length).toBeLessThanOrEqual(400);
    expect(dy!.length).toBe(dx.length);
    // The envelope survives: the spikes and the sine's extremes are all there.
    for (let i = 0; i < n; i += 9973) expect(dy).toContain(1000 + i);
    expect(Math.min(...(dy as number[]))).toBeCloseTo(Math.min(...y), 6);
    // x stays ascending (uPlot's contract).
    for (let i = 1; i < dx.length; i++) expect(dx[i]!).toBeGreaterThanOrEqual(dx[i - 1]!);
  });

  it('puts min and max of a bucket in the order they occurred', () => {
    const x = ramp(1000, (i) => i);
    const falling = ramp(1000, (i) => 5 - i);
    const [, dy] = decimate(x, [falling], 1000, { lo: 0, hi: 999, buckets: 1 });
    expect(dy).toEqual([5, -994]);
  });

  it('resolves the zoomed range finely and the rest coarsely', () => {
    const n = 50_000;
    const x = ramp(n, (i) => i * 2);
    const y = ramp(n, (i) => i);
    const [dx] = decimate(x, [y], n, { lo: 40_000, hi: 40_200, buckets: 500, outsideBuckets: 8 });
    const inside = dx.filter((t) => t! >= 40_000 && t! <= 40_200);
    // 101 samples in the zoom window: all kept.
    expect(inside.length).toBe(101);
    expect(dx.length).toBeLessThan(101 + 4 * 8 + 1);
    expect(dx[0]).toBe(0);
    expect(dx[dx.length - 1]).toBe((n - 1) * 2);
  });

  it('binary searches the visible range', () => {
    const x = [0, 1, 1, 2, 5];
    expect(lowerBound(x, 5, 1)).toBe(1);
    expect(upperBound(x, 5, 1)).toBe(3);
    expect(lowerBound(x, 5, 6)).toBe(5);
  });

  it('gives the same points with its kept block summaries as without, while rows are appended and after they change', () => {
    let seed = 3;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    const n = 20_000;
    const x = ramp(n, (i) => i * 0.5);
    const y = ramp(n, (i) => (rnd() < 0.01 ? NaN : Math.sin(i / 40) + rnd()));
    const kept = new Decimator();
    for (const length of [100, 5_000, 5_001, 12_345, 20_000]) {
      const opts = { lo: 1000, hi: x[length - 1]!, buckets: 150, outsideBuckets: 8 };
      expect(kept.run(x, [y], length, { ...opts, rowsKey: 1 }).map((a) => Array.from(a))).toEqual(decimate(x, [y], length, opts));
    }
    // Rows rewritten (a store thinned): a new key, summaries rebuilt.
    y.reverse();
    const opts = { lo: 0, hi: x[n - 1]!, buckets: 300 };
    expect(kept.run(x, [y], n, { ...opts, rowsKey: 2 }).map((a) => Array.from(a))).toEqual(decimate(x, [y], n, opts));
  });

  it('reuses its buffers from run to run; a series with gaps comes with nulls', () => {
    const d = new Decimator();
    const n = 10_000;
    const x = ramp(n, (i) => i);
    const y = ramp(n, (i) => Math.sin(i / 30));
    const opts = { lo: 0, hi: n - 1, buckets: 100 };
    const [x1, y1] = d.run(x, [y], n, opts);
    const [x2, y2] = d.run(x, [y], n, opts);
    expect(x2).toBe(x1);
    expect(y2).toBe(y1);
    expect(y1).toBeInstanceOf(Float64Array);
    const holed = y.slice();
    holed.fill(NaN, 0, 500);
    const [, y3] = d.run(x, [holed], n, opts);
    expect(Array.isArray(y3)).toBe(true);
    expect((y3 as (number | null)[]).slice(0, 4)).toEqual([null, null, null, null]);
  });
});
