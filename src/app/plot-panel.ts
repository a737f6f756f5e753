/**
 * A plot window (OSK's Figures → Graph), with uPlot: chosen columns over mission time (as
 * mission-elapsed time T+… or UTC, readable at any span), or one column against another (X–Y).
 * One y axis per unit, coloured like its first series; log scale; drag a box to zoom x and y
 * (a mostly horizontal drag zooms x only), the wheel zooms y, Shift+wheel pans y, a double
 * click resets. Data is decimated per pixel (min/max, decimate.ts) for the visible x range and
 * redrawn only when the frame's sample changed. Exports: CSV of every row it names (the result
 * table's rows when the page kept a thinned copy with fewer) and a 2× PNG with title and legend.
 */
import uPlot from 'uplot';
import type { ColumnInfo } from '../../worker/protocol.js';
import { Decimator } from './decimate.js';
import { download, isoStamp } from './download.js';
import { registerPanel, type FrameSample, type Panel, type PanelFrame } from './panels.js';
import type { TelemetryStore } from './telemetry-store.js';

export const PLOT_KIND = 'plot';

/** What a plot shows; saved with the layout. */
export interface PlotState {
  readonly headers: readonly string[];
  /** The x column of an X–Y plot; absent: mission time. */
  readonly x?: string;
  readonly time?: TimeMode;
  readonly logY?: boolean;
}

export interface PlotParams extends PlotState {
  /** The data the plot belongs to (it keeps it when another source is shown). */
  readonly store: TelemetryStore;
  /** Told when the user changes the state (time mode, log scale). */
  readonly onChange?: (state: PlotState) => void;
  /** Full-resolution rows of table columns, for a CSV export of a thinned store. */
  readonly fullTable?: () => Promise<Blob | undefined>;
}

export type TimeMode = 'met' | 'utc';

export const SERIES_COLOURS = ['#4fc3f7', '#ffb74d', '#81c784', '#f06292', '#ba68c8', '#fff176', '#4db6ac', '#e57373'];
const AXIS_COLOUR = '#9aa8b1';
const font = (px: number) => `${px}px ui-monospace, 'DejaVu Sans Mono', monospace`;
/** Tick steps of the time axis in seconds: whole seconds, minutes, hours, days. */
const TIME_INCRS = [0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800, 21600, 43200, 86400, 172800, 432000, 864000, 2592000, 7776000, 31536000];
/** X–Y plots draw at most this many points. */
const XY_POINTS = 4000;

export function columnLabel(c: ColumnInfo): string {
  return c.unit ? `${c.header} [${c.unit}]` : c.header;
}

export class PlotPanel implements Panel {
  private plot!: uPlot;
  private readonly host = document.createElement('div');
  private readonly frame: PanelFrame;
  private readonly store: TelemetryStore;
  private readonly params: PlotParams;
  private readonly columns: ColumnInfo[];
  private readonly units: string[];
  private time: TimeMode;
  private logY: boolean;
  private drawnVersion = -1;
  /** Set when the size, zoom or options changed: redraw even without new data. */
  private dirty = true;
  /** The zoomed x range, or undefined when the plot follows the whole run. */
  private zoom: [number, number] | undefined;
  private readonly yZoom = new Map<string, [number, number]>();
  private size = { width: 400, height: 240 };
  private indexes: number[] = [];
  private readonly ys: Float64Array[] = [];
  /** The store's column count when indexes were looked up (subscriptions add columns). */
  private indexedColumns = -1;
  private readonly decimator = new Decimator();
  private readonly timeTool: HTMLButtonElement | undefined;
  private readonly logTool: HTMLButtonElement;

  constructor(frame: PanelFrame, params: PlotParams) {
    this.frame = frame;
    this.params = params;
    this.store = params.store;
    this.time = params.time ?? 'met';
    this.logY = params.logY ?? false;
    this.columns = params.headers.map((h) => this.store.columns.find((c) => c.header === h) ?? { header: h, model: '', variable: h });
    this.units = [...new Set(this.columns.map((c) => c.unit ?? ''))];
    this.host.className = 'plot-host';
    frame.body.append(this.host);
    const key = frame.key;
    if (!params.x) {
      this.timeTool = frame.addTool('MET', `${key}-time`, 'Time axis: mission-elapsed time (T+) or UTC', () => {
        this.time = this.time === 'met' ? 'utc' : 'met';
        this.rebuild();
      });
    }
    this.logTool = frame.addTool('lin', `${key}-log`, 'y scale: linear or logarithmic', () => {
      this.logY = !this.logY;
      this.yZoom.clear();
      this.rebuild();
    });
    frame.addTool('PNG', `${key}-png`, 'Export the plot as PNG (2×, with title and legend)', () => void this.exportPng());
    frame.addTool('CSV', `${key}-csv`, 'Export the plotted columns, every row, as CSV', () => void this.exportCsv());
    this.rebuild();
  }

  state(): PlotState {
    return { headers: this.params.headers, ...(this.params.x ? { x: this.params.x } : {}), time: this.time, logY: this.logY };
  }

  draw(sample: FrameSample): void {
    const store = this.store;
    const version = sample.store === store ? sample.version : this.drawnVersion;
    if (version === this.drawnVersion && !this.dirty) return;
    const n = sample.store === store ? sample.row + 1 : store.length;
    this.plot.setData(this.data(n) as uPlot.AlignedData, this.zoom === undefined);
    this.drawnVersion = version;
    this.dirty = false;
  }

  resize(width: number, height: number): void {
    const legend = this.host.querySelector<HTMLElement>('.u-legend')?.offsetHeight ?? 0;
    this.size = { width: Math.max(100, width), height: Math.max(80, height - legend - 4) };
    this.plot.setSize(this.size);
    this.dirty = true;
  }

  dispose(): void {
    this.plot.destroy();
  }

  private data(n: number): uPlot.AlignedData {
    const store = this.store;
    if (this.indexedColumns !== store.columns.length) {
      this.indexedColumns = store.columns.length;
      this.indexes = this.params.headers.map((h) => store.columns.findIndex((c) => c.header === h));
    }
    const ys = this.ys;
    ys.length = this.indexes.length;
    // Columns grow (new arrays) as rows arrive: looked up again every time, nothing allocated.
    for (let k = 0; k < ys.length; k++) ys[k] = this.indexes[k]! < 0 ? nanColumn(n) : store.column(this.indexes[k]!);
    if (this.params.x) {
      const xi = store.columns.findIndex((c) => c.header === this.params.x);
      const xs = xi < 0 ? nanColumn(n) : store.column(xi);
      const stride = Math.max(1, Math.ceil(n / XY_POINTS));
      const pick = (a: Float64Array) => {
        const out: (number | null)[] = [];
        for (let i = 0; i < n; i += stride) out.push(Number.isFinite(a[i]!) ? a[i]! : null);
        if (n > 0 && (n - 1) % stride !== 0) out.push(a[n - 1]!);
        return out;
      };
      const x = pick(xs);
      return [null, ...ys.map((y) => [x, pick(y)])] as unknown as uPlot.AlignedData;
    }
    const t = store.times;
    const lo = this.zoom ? this.zoom[0] : (t[0] ?? 0);
    const hi = this.zoom ? this.zoom[1] : (t[n - 1] ?? 0);
    return this.decimator.run(t, ys, n, { lo, hi, buckets: Math.max(50, Math.round(this.plot.bbox.width / devicePixelRatio)), rowsKey: store.rowsVersion }) as unknown as uPlot.AlignedData;
  }

  /** (Re)creates the uPlot for the current options, keeping the data and the x zoom. */
  private rebuild(): void {
    this.plot?.destroy();
    const empty = this.params.x ? [null, ...this.columns.map(() => [[], []])] : [[], ...this.columns.map(() => [])];
    this.plot = new uPlot(this.options(1, this.size), empty as unknown as uPlot.AlignedData, this.host);
    this.wireZoom(this.plot);
    if (this.timeTool) this.timeTool.textContent = this.time === 'met' ? 'MET' : 'UTC';
    this.logTool.textContent = this.logY ? 'log' : 'lin';
    this.frame.root.dataset['time'] = this.time;
    this.frame.root.dataset['log'] = String(this.logY);
    this.dirty = true;
    this.params.onChange?.(this.state());
  }

  /** uPlot options at `scale` times the screen's sizes (2 for the PNG export). */
  private options(scale: number, size: { width: number; height: number }): uPlot.Options {
    const f = font(11 * scale);
    const axisBase = { stroke: AXIS_COLOUR, font: f, labelFont: f, grid: { stroke: '#26323b', width: scale }, ticks: { stroke: '#26323b', width: scale, size: 5 * scale }, gap: 4 * scale };
    const xy = this.params.x !== undefined;
    const xColumn = xy ? this.store.columns.find((c) => c.header === this.params.x) : undefined;
    const origin = this.store.times[0] ?? 0;
    const root = this.frame.root;
    const record = (axis: string, labels: string[]) => (root.dataset[axis] = labels.join('|'));
    const colourOf = (unit: string) => SERIES_COLOURS[this.columns.findIndex((c) => (c.unit ?? '') === unit) % SERIES_COLOURS.length]!;
    const xAxis: uPlot.Axis = xy
      ? { ...axisBase, label: xColumn ? columnLabel(xColumn) : this.params.x!, labelSize: 16 * scale, size: 30 * scale, values: (_u, splits) => tag(record, 'xTicks', tickLabels(splits)) }
      : {
          ...axisBase,
          space: 90 * scale,
          size: 44 * scale,
          incrs: TIME_INCRS,
          splits: (_u, _i, min, max, incr) => timeSplits(min, max, incr, this.time === 'met' ? origin : 0),
          values: (_u, splits, _i, _space, incr) => tag(record, 'xTicks', this.time === 'met' ? metLabels(splits, origin, incr) : utcLabels(splits, incr)),
        };
    const yScales: uPlot.Scales = {};
    for (const u of this.units) {
      yScales[scaleKey(u)] = {
        distr: this.logY ? 3 : 1,
        log: 10,
        range: (_u, min, max) => this.yZoom.get(scaleKey(u)) ?? (this.logY ? uPlot.rangeLog(Math.max(min, 1e-300), Math.max(max, 1e-300), 10, true) : uPlot.rangeNum(min, max, 0.1, true)),
      };
    }
    return {
      width: size.width * scale,
      height: size.height * scale,
      ...(xy ? { mode: 2 as const } : {}),
      scales: { x: { time: false, ...(xy ? { auto: true } : {}) }, ...yScales },
      legend: { show: scale === 1 },
      series: [
        xy ? {} : { label: 'Mission time', value: (_u, v) => (v == null ? '—' : this.time === 'met' ? metStamp(v - origin) : `${isoStamp(v * 1000)} UTC`) },
        ...this.columns.map((c, i) => ({
          label: columnLabel(c),
          scale: scaleKey(c.unit ?? ''),
          stroke: SERIES_COLOURS[i % SERIES_COLOURS.length]!,
          // 1 px: Skia strokes a hairline ~7× faster than 1.5 px, which matters for a decimated
          // min/max zigzag drawn in software 20 times a second.
          width: scale,
          points: { show: xy, size: 2 * scale, fill: SERIES_COLOURS[i % SERIES_COLOURS.length]! },
        })),
      ],
      axes: [
        xAxis,
        ...this.units.map((u, k) => ({
          ...axisBase,
          scale: scaleKey(u),
          side: k % 2 === 0 ? 3 : 1,
          stroke: colourOf(u),
          label: u ? `[${u}]` : '',
          labelSize: 16 * scale,
          grid: k === 0 ? axisBase.grid : { show: false },
          size: (self: uPlot, values: string[] | null) => axisSize(self, values, f, scale),
          values: (_u: uPlot, splits: number[]) => tag(record, `yTicks${k}`, tickLabels(splits)),
        })),
      ],
      cursor: { drag: { x: true, y: true, uni: 30, setScale: false } },
      hooks: {
        setScale: [(u, key) => key === 'x' && this.scaleChanged(u)],
        setSelect: [(u) => this.selected(u)],
      },
    };
  }

  /** A dragged box: x zoom from its width, y zoom (every y scale) from its height. */
  private selected(u: uPlot): void {
    const { left, top, width, height } = u.select;
    if (width < 3 && height < 3) return;
    const full = u.bbox.height / devicePixelRatio;
    if (height > 2 && height < full - 1) {
      for (const unit of this.units) {
        const key = scaleKey(unit);
        this.yZoom.set(key, [u.posToVal(top + height, key), u.posToVal(top, key)]);
      }
    }
    u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
    if (width > 2 && width < u.bbox.width / devicePixelRatio - 1) u.setScale('x', { min: u.posToVal(left, 'x'), max: u.posToVal(left + width, 'x') });
    this.dirty = true;
  }

  private wireZoom(u: uPlot): void {
    u.over.addEventListener('dblclick', () => {
      this.yZoom.clear();
      this.zoom = undefined;
      this.dirty = true;
    });
    u.over.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        const y = e.offsetY;
        for (const unit of this.units) {
          const key = scaleKey(unit);
          const s = u.scales[key]!;
          if (s.min == null || s.max == null) continue;
          const at = u.posToVal(y, key);
          const log = this.logY;
          const tf = (v: number) => (log ? Math.log10(v) : v);
          const inv = (v: number) => (log ? 10 ** v : v);
          const [a, b, c] = [tf(s.min), tf(s.max), tf(at)];
          const range: [number, number] = e.shiftKey
            ? [inv(a + ((b - a) * Math.sign(e.deltaY)) / 10), inv(b + ((b - a) * Math.sign(e.deltaY)) / 10)]
            : [inv(c - (c - a) * (e.deltaY > 0 ? 1.25 : 0.8)), inv(c + (b - c) * (e.deltaY > 0 ? 1.25 : 0.8))];
          this.yZoom.set(key, range);
        }
        this.dirty = true;
      },
      { passive: false },
    );
  }

  /** Drag-zoom and double-click reset both arrive here as a new x scale. */
  private scaleChanged(u: uPlot): void {
    if (this.params.x) return;
    const x = u.data[0];
    const min = u.scales.x!.min;
    const max = u.scales.x!.max;
    if (min == null || max == null || x.length === 0) return;
    const whole = min <= x[0]! && max >= x[x.length - 1]!;
    const zoom: [number, number] | undefined = whole ? undefined : [min, max];
    if (String(zoom) !== String(this.zoom)) this.dirty = true;
    this.zoom = zoom;
  }

  /** The plot drawn again at twice the size, a title above and the legend below it. */
  private async exportPng(): Promise<void> {
    const scale = 2;
    const box = document.createElement('div');
    box.style.cssText = 'position:fixed;left:-10000px;top:0;';
    document.body.append(box);
    // A copy: the live plot's data are views the next frame's decimation writes over.
    const data = this.plot.data.map((a) => (a ? Array.from(a as ArrayLike<number | null>) : a)) as uPlot.AlignedData;
    const big = new uPlot({ ...this.options(scale, this.size), legend: { show: false } }, data, box);
    if (this.zoom) big.setScale('x', { min: this.zoom[0], max: this.zoom[1] });
    // uPlot sizes and draws in a microtask after construction.
    await new Promise((r) => setTimeout(r, 0));
    const src = big.ctx.canvas;
    const pad = 12 * scale;
    const titleH = 22 * scale;
    const lineH = 16 * scale;
    const labels = this.columns.map((c) => columnLabel(c));
    const c = document.createElement('canvas');
    c.width = src.width + 2 * pad;
    c.height = titleH + src.height + pad + labels.length * lineH + pad;
    const ctx = c.getContext('2d')!;
    ctx.fillStyle = '#141b21';
    ctx.fillRect(0, 0, c.width, c.height);
    ctx.fillStyle = '#cfd8dc';
    ctx.font = `600 ${13 * scale}px sans-serif`;
    ctx.textBaseline = 'middle';
    ctx.fillText(this.frame.root.getAttribute('aria-label') ?? 'Plot', pad, titleH / 2 + 2 * scale);
    ctx.drawImage(src, pad, titleH);
    ctx.font = font(11 * scale);
    labels.forEach((l, i) => {
      const y = titleH + src.height + pad + i * lineH + lineH / 2;
      ctx.fillStyle = SERIES_COLOURS[i % SERIES_COLOURS.length]!;
      ctx.fillRect(pad, y - scale, 18 * scale, 3 * scale);
      ctx.fillStyle = '#cfd8dc';
      ctx.fillText(l, pad + 26 * scale, y);
    });
    big.destroy();
    box.remove();
    const blob = await new Promise<Blob | null>((r) => c.toBlob(r));
    if (blob) download(blob, `${this.frame.key}.png`);
  }

  /**
   * Every row of the plotted columns. A long run's store keeps every n-th row only; then the
   * rows come from the simulator's result table when all columns are in it, and otherwise the
   * file says in its first line which rows it holds.
   */
  private async exportCsv(): Promise<void> {
    const store = this.store;
    const header = ['Mission Time', ...this.columns.map((c) => columnLabel(c))].map(csvCell).join(',');
    if (store.stride > 1 && this.params.fullTable) {
      // The table has the rows the input's log interval asks for: used when they are more.
      const table = await this.params.fullTable();
      const csv = table && (await tableToCsv(table, this.params.headers, header));
      if (csv && csv.rows > store.length) return download(csv.blob, `${this.frame.key}.csv`);
    }
    const cols = this.indexes.map((i) => (i < 0 ? undefined : store.column(i)));
    const lines = store.stride > 1 ? [`# one row in ${store.stride} of the run (the page keeps a thinned copy of long runs)`, header] : [header];
    for (let r = 0; r < store.length; r++) {
      lines.push([isoStamp(store.times[r]! * 1000), ...cols.map((c) => (c ? String(c[r]) : ''))].join(','));
    }
    download(new Blob([lines.join('\n') + '\n'], { type: 'text/csv' }), `${this.frame.key}.csv`);
  }
}

/**
 * The columns `headers` of an OSK result table (streamed, any size) as CSV, one line per row
 * (the row OSK repeats when a run stops counts once); undefined if a column is missing.
 */
export async function tableToCsv(table: Blob, headers: readonly string[], csvHeader: string): Promise<{ blob: Blob; rows: number } | undefined> {
  const reader = table.stream().pipeThrough(new TextDecoderStream()).getReader();
  const parts: string[] = [csvHeader + '\n'];
  let rest = '';
  let picks: number[] | undefined;
  let inRows = false;
  let batch: string[] = [];
  let rows = 0;
  let lastTime = '';
  for (;;) {
    const { value, done } = await reader.read();
    const text = rest + (value ?? '');
    const lines = text.split('\n');
    rest = done ? '' : lines.pop()!;
    for (const raw of lines) {
      const line = raw.replace(/\r$/, '');
      if (!inRows) {
        if (line.trim().toLowerCase() === 'result-table:') inRows = true;
        continue;
      }
      const cells = line.split('\t');
      if (!picks) {
        picks = headers.map((h) => cells.findIndex((c) => c.trim() === h));
        if (picks.some((p) => p < 0)) return undefined;
        continue;
      }
      if (line.trim() === '') {
        inRows = false;
        continue;
      }
      // OSK's first row (mission time 0, before the first step) is left out, as in the plot.
      if (cells[0]!.startsWith('1970-01-01T00:00:00') || cells[0] === lastTime) continue;
      lastTime = cells[0]!;
      rows++;
      batch.push([cells[0]!.trim(), ...picks.map((p) => (cells[p] ?? '').trim())].join(','));
      if (batch.length >= 4096) {
        parts.push(batch.join('\n') + '\n');
        batch = [];
      }
    }
    if (done) break;
  }
  if (batch.length) parts.push(batch.join('\n') + '\n');
  return picks ? { blob: new Blob(parts, { type: 'text/csv' }), rows } : undefined;
}

function tag(record: (axis: string, labels: string[]) => void, axis: string, labels: string[]): string[] {
  record(axis, labels);
  return labels;
}

function nanColumn(n: number): Float64Array {
  return new Float64Array(n).fill(NaN);
}

function scaleKey(unit: string): string {
  return unit ? `y ${unit}` : 'y';
}

/** Tick positions at whole multiples of `incr` counted from `origin` (MET) or the epoch (UTC). */
export function timeSplits(min: number, max: number, incr: number, origin: number): number[] {
  const out: number[] = [];
  const first = origin + Math.ceil((min - origin) / incr - 1e-9) * incr;
  for (let v = first; v <= max + 1e-9 && out.length < 500; v += incr) out.push(v);
  return out;
}

/** "T+01:30:00", "T+2d 06:00", "T+12d": as precise as the tick step needs. */
export function metLabels(splits: readonly number[], origin: number, incr: number): string[] {
  return splits.map((v) => {
    const s = Math.round((v - origin) * 1000) / 1000;
    const sign = s < 0 ? '−' : '+';
    const a = Math.abs(s);
    const d = Math.floor(a / 86400);
    const hms = hmsText(a - d * 86400, incr);
    if (incr >= 86400) return `T${sign}${d}d`;
    return `T${sign}${d > 0 ? `${d}d ` : ''}${hms}`;
  });
}

function hmsText(sec: number, incr: number): string {
  const h = Math.floor(sec / 3600);
  const m = Math.floor((sec % 3600) / 60);
  const s = sec % 60;
  const two = (n: number) => String(n).padStart(2, '0');
  if (incr >= 60) return `${two(h)}:${two(m)}`;
  const secs = incr >= 1 ? two(Math.round(s)) : s.toFixed(1).padStart(4, '0');
  return `${two(h)}:${two(m)}:${secs}`;
}

/** UTC ticks: the date alone for steps of a day or more; else the time, the date under its first tick and where the day changes. */
export function utcLabels(splits: readonly number[], incr: number): string[] {
  let day = '';
  return splits.map((ts) => {
    const iso = new Date(Math.round(ts * 1000)).toISOString();
    const date = iso.slice(0, 10);
    if (incr >= 86400) return date;
    const time = iso.slice(11, incr >= 60 ? 16 : incr >= 1 ? 19 : 21);
    const label = date === day ? time : `${time}\n${date}`;
    day = date;
    return label;
  });
}

/** A mission-elapsed time stamp for the legend: T+1d 02:03:04.500. */
function metStamp(sec: number): string {
  const a = Math.abs(sec);
  const d = Math.floor(a / 86400);
  const r = a - d * 86400;
  const h = Math.floor(r / 3600);
  const m = Math.floor((r % 3600) / 60);
  const s = (r % 60).toFixed(3).padStart(6, '0');
  const two = (n: number) => String(n).padStart(2, '0');
  return `T${sec < 0 ? '−' : '+'}${d > 0 ? `${d}d ` : ''}${two(h)}:${two(m)}:${s}`;
}

/**
 * Tick labels that are all different and no longer than needed: the fewest significant digits
 * that tell every tick apart (18.8, 18.82, 18.84 — not 18.8 five times), in exponent notation
 * for large or tiny magnitudes (5.6002e6).
 */
export function tickLabels(splits: readonly number[]): string[] {
  const finite = splits.filter(Number.isFinite);
  const mag = Math.max(...finite.map(Math.abs), 0);
  const exp = mag >= 1e5 || (mag > 0 && mag < 1e-3);
  for (let p = 1; p <= 17; p++) {
    const labels = splits.map((v) => formatTick(v, p, exp));
    if (new Set(labels).size === labels.length) return labels;
  }
  return splits.map((v) => String(v));
}

function formatTick(v: number, digits: number, exp: boolean): string {
  if (v === 0 || Math.abs(v) < 1e-300) return '0';
  if (!exp) return String(+v.toPrecision(digits));
  const [m, e] = v.toExponential(digits - 1).split('e');
  const mant = m!.includes('.') ? m!.replace(/\.?0+$/, '') : m!;
  return `${mant}e${Number(e)}`;
}

/** Axis width from its widest tick label (uPlot's own size is fixed). */
function axisSize(u: uPlot, values: string[] | null, f: string, scale: number): number {
  const widest = (values ?? []).reduce((a, v) => (v.length > a.length ? v : a), '');
  u.ctx.font = f;
  return Math.ceil(u.ctx.measureText(widest).width / devicePixelRatio) + 30 * scale;
}

function csvCell(s: string): string {
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

registerPanel<PlotParams>({
  kind: PLOT_KIND,
  title: 'Plot',
  size: { cols: 9, rows: 3 },
  multiple: true,
  create: (frame, _ctx, params) => {
    const n = frame.key.slice(PLOT_KIND.length + 1);
    const label = (h: string) => {
      const c = params.store.columns.find((x) => x.header === h);
      return c ? columnLabel(c) : h;
    };
    const over = params.x ? ` vs ${label(params.x)}` : '';
    frame.setTitle(`Plot ${n}: ${params.headers.map(label).join(', ')}${over}`);
    return new PlotPanel(frame, params);
  },
});
