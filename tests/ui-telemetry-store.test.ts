import { describe, expect, it } from 'vitest';
import type { ColumnInfo } from '../worker/protocol.js';
import { TelemetryStore } from '../src/app/telemetry-store.js';

const column = (i: number): ColumnInfo => ({ header: `M-V${i}`, model: 'M', variable: `v${i}` }) as ColumnInfo;

/** Appends `rows` rows of `width` values from step `from` on; returns the next step. */
function feed(store: TelemetryStore, rows: number, width: number, from: number): number {
  const steps = Float64Array.from({ length: rows }, (_, r) => from + r);
  const values = new Float64Array(rows * width).map((_, k) => from + Math.floor(k / width));
  store.append(rows, width, steps, steps.map((s) => s * 1000), values);
  return from + rows;
}

describe('telemetry store', () => {
  it('stays within its budget when a column is added to a full store, keeping the latest row', () => {
    const budget = 12_000;
    const store = new TelemetryStore(budget);
    store.reset([column(0), column(1), column(2), column(3)], 'x.xml');
    let step = feed(store, 1999, 4, 1);
    expect(store.stride).toBe(1);
    // Five more columns: 9 + 2 values a row allow 1090 rows, fewer than the 1999 kept.
    for (let i = 4; i < 9; i++) store.addColumn(column(i));
    for (let k = 0; k < 20; k++) step = feed(store, 500, 9, step);
    expect(store.length * (store.columns.length + 2)).toBeLessThanOrEqual(budget);
    expect(store.steps[store.length - 1]).toBe(step - 1);
    expect(store.column(8)[store.length - 1]).toBe(step - 1);
    // The whole span is kept, thinned, in order.
    expect(store.steps[0]).toBe(1);
    const kept = Array.from(store.steps.subarray(0, store.length));
    expect(kept.every((s, i) => i === 0 || s > kept[i - 1]!)).toBe(true);
    expect(store.stride).toBeGreaterThan(1);
  });
});
