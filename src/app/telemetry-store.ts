/**
 * The UI's copy of the telemetry (see the contract in worker/protocol.ts), kept column-wise so
 * plots, the ground track and the 3D view read it without copying. Times are mission time in
 * seconds since the Unix epoch (uPlot's time unit). Every panel reads this one store, whether the
 * data comes from the in-page worker, a remote osk-sim or a result table opened from disk.
 *
 * Memory is bounded: a run at full speed makes thousands of rows a second. When the store holds
 * its budget of values, it keeps every other row and from then on only every second new row
 * (then every fourth, …), so a long run keeps its whole time span at a coarser step — the plots'
 * per-pixel decimation then works on what is kept. The latest row is always kept (until the
 * next one replaces it, if thinning would drop it), so every panel can show the current state.
 */
import type { ColumnInfo } from '../../worker/protocol.js';

/** Values (rows × columns) kept at most: 64 MB of doubles. */
const VALUE_BUDGET = 8_000_000;

let epochs = 0;

export class TelemetryStore {
  columns: ColumnInfo[] = [];
  /** Changes on every reset, unique across stores: panels start over when it differs. */
  epoch = ++epochs;
  length = 0;
  /** Incremented on every change; panels redraw when it differs from what they drew. */
  version = 0;
  /** Incremented when rows already kept change or move (reset, thinning, a new column), not when rows are added. */
  rowsVersion = 0;
  /** Names the data source in panel titles (the input file or the opened table). */
  source = '';
  /** Keep one row in this many (1 until the budget is first reached). */
  stride = 1;
  /** Whether rows carry the simulator's step count (a table opened from disk has none). */
  hasSteps = true;
  private arrived = 0;
  /** The last row is one thinning would drop: the next row overwrites it. */
  private provisional = false;
  private capacity = 0;
  private timeData = new Float64Array(0);
  private stepData = new Float64Array(0);
  private data: Float64Array[] = [];

  constructor(private readonly budget = VALUE_BUDGET) {}

  get times(): Float64Array {
    return this.timeData;
  }
  get steps(): Float64Array {
    return this.stepData;
  }
  column(index: number): Float64Array {
    return this.data[index]!;
  }

  /** Index of the first column of this variable (case-insensitive: OSK headers upper-case). */
  findVariable(variable: string): number {
    const v = variable.toUpperCase();
    return this.columns.findIndex((c) => c.variable.toUpperCase() === v);
  }

  reset(columns: readonly ColumnInfo[], source: string): void {
    this.columns = [...columns];
    this.source = source;
    this.length = 0;
    this.capacity = 0;
    this.stride = 1;
    this.arrived = 0;
    this.provisional = false;
    this.hasSteps = true;
    this.timeData = new Float64Array(0);
    this.stepData = new Float64Array(0);
    this.data = columns.map(() => new Float64Array(0));
    this.epoch = ++epochs;
    this.version++;
    this.rowsVersion++;
  }

  /** A new column (a subscription); rows before it are NaN. */
  addColumn(column: ColumnInfo): number {
    this.columns.push(column);
    this.data.push(new Float64Array(this.capacity).fill(NaN));
    this.version++;
    this.rowsVersion++;
    return this.columns.length - 1;
  }

  /**
   * Appends `rows` rows of `width` row-major values; columns beyond `width` get NaN. The step-0
   * row that OSK stamps with mission time 0 (1970, partly uninitialised values) is left out, as
   * Java OSK's plot windows leave out the result table's 1970 row.
   */
  append(rows: number, width: number, steps: Float64Array, timesMs: Float64Array, values: Float64Array): void {
    for (let r = 0; r < rows; r++) {
      if (timesMs[r] === 0) continue;
      const keep = this.arrived++ % this.stride === 0;
      if (!this.provisional) {
        // ≥, and again: a column added to a full store lowers the row limit below the length.
        while (this.length >= this.maxRows()) this.halve();
        this.reserve(this.length + 1);
        this.length++;
      }
      this.provisional = !keep;
      const i = this.length - 1;
      this.timeData[i] = timesMs[r]! / 1000;
      this.stepData[i] = steps[r]!;
      for (let c = 0; c < this.data.length; c++) this.data[c]![i] = c < width ? values[r * width + c]! : NaN;
    }
    this.version++;
  }

  /** Loads whole columns at once (a result table opened from disk). */
  load(columns: readonly ColumnInfo[], source: string, timesMs: Float64Array, values: readonly Float64Array[]): void {
    this.reset(columns, source);
    this.reserve(timesMs.length);
    for (let i = 0; i < timesMs.length; i++) {
      this.timeData[i] = timesMs[i]! / 1000;
      this.stepData[i] = i + 1;
    }
    values.forEach((v, c) => this.data[c]!.set(v));
    this.length = timesMs.length;
    this.hasSteps = false;
    this.version++;
  }

  private maxRows(): number {
    return Math.max(2, Math.floor(this.budget / Math.max(1, this.data.length + 2)));
  }

  /** Keeps rows 0, 2, 4, …; new rows are thinned the same way from now on. */
  private halve(): void {
    const n = Math.ceil(this.length / 2);
    for (const a of [this.timeData, this.stepData, ...this.data]) {
      for (let i = 0; i < n; i++) a[i] = a[2 * i]!;
    }
    this.length = n;
    this.rowsVersion++;
    this.stride *= 2;
    this.arrived = 1;
    this.provisional = false;
  }

  /**
   * Room for n rows. The first time, for the whole budget at once: growing step by step copied
   * every column at each doubling (tens of MB in one frame, near the end), and untouched pages
   * of a large typed array cost no memory until rows are written to them.
   */
  private reserve(n: number): void {
    if (n <= this.capacity) return;
    const cap = Math.max(n, this.maxRows());
    this.timeData = grow(this.timeData, cap);
    this.stepData = grow(this.stepData, cap);
    this.data = this.data.map((d) => grow(d, cap));
    this.capacity = cap;
  }
}

function grow(a: Float64Array, cap: number): Float64Array<ArrayBuffer> {
  const b = new Float64Array(cap);
  b.set(a);
  return b;
}
