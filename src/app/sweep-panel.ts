/**
 * The Sweep panel: takes a sweep spec (the same YAML/JSON as `osk-sim sweep`, or a form for one
 * or two parameters), runs it on navigator.hardwareConcurrency Web Workers with the same kernel,
 * and shows an envelope plot of a column over time, a scatter of a metric against a parameter
 * and the summary table, with CSV download. The page thread only draws, and a frame governor
 * holds workers back while the page misses frames: the live panels stay fluid during a sweep.
 */
import type { CaseResult } from '../sweep/case-runner.js';
import { parseSweepSpec, type SweepSpec } from '../sweep/spec.js';
import { csvCells, summaryCsv, summaryHeader, summaryRow } from '../sweep/summary.js';
import { download } from './download.js';
import { examples } from './examples.js';
import { registerPanel } from './panels.js';
import { FrameGovernor } from './frame-governor.js';
import { drawEnvelope, drawScatter, envelope, type Envelope } from './sweep-plots.js';
import './sweep-panel.css';
import type { FromSweepWorker, ToSweepWorker } from './sweep-worker.js';

const specSources = import.meta.glob<string>('../../work/sweep-*.yaml', { query: '?raw', import: 'default' });
const specExamples = Object.entries(specSources)
  .map(([path, load]) => ({ name: path.slice(path.lastIndexOf('/') + 1), load }))
  .sort((a, b) => a.name.localeCompare(b.name));

/** One Web Worker per core; the frame governor makes room for the page when it needs it. */
function defaultWorkers(): number {
  return Math.max(1, navigator.hardwareConcurrency || 2);
}

/** How often the envelope and the table are rebuilt while results come in (longer for big sweeps). */
const redrawMs = (cases: number) => Math.min(2000, 250 + cases);

interface Run {
  readonly spec: SweepSpec;
  readonly columns: readonly string[];
  readonly workers: Worker[];
  /** Workers without a case in hand, ready for one when the governor allows. */
  readonly idle: Worker[];
  readonly governor: FrameGovernor;
  readonly results: Map<number, CaseResult>;
  nominal: CaseResult | null;
  count: number;
  next: number;
  nominalSent: boolean;
  readonly t0: number;
  finished: boolean;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Partial<HTMLElementTagNameMap[K]> & { testid?: string } = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const { testid, ...rest } = props;
  const e = Object.assign(document.createElement(tag), rest);
  if (testid) e.dataset['testid'] = testid;
  e.append(...children);
  return e;
}

export class SweepPanel {
  private readonly specText = el('textarea', { testid: 'sweep-spec', spellcheck: false, rows: 14, ariaLabel: 'Sweep spec (YAML or JSON)' });
  private readonly workersInput = el('input', { testid: 'sweep-workers', type: 'number', min: '1', max: '64', value: String(defaultWorkers()), ariaLabel: 'Web Workers' });
  private readonly status = el('span', { testid: 'sweep-status', className: 'sweep-status' }, 'No sweep run yet.');
  private readonly error = el('pre', { testid: 'sweep-error', className: 'sweep-error', hidden: true });
  private readonly envelopeColumn = el('select', { testid: 'sweep-envelope-column', ariaLabel: 'Envelope column' });
  private readonly envelopeCanvas = el('canvas', { testid: 'sweep-envelope', className: 'sweep-canvas' });
  private readonly scatterMetric = el('select', { testid: 'sweep-scatter-metric', ariaLabel: 'Scatter metric' });
  private readonly scatterParam = el('select', { testid: 'sweep-scatter-param', ariaLabel: 'Scatter parameter' });
  private readonly scatterCanvas = el('canvas', { testid: 'sweep-scatter', className: 'sweep-canvas' });
  private readonly table = el('table', { testid: 'sweep-table', className: 'sweep-table' });
  private readonly runButton = el('button', { testid: 'sweep-run', type: 'button', textContent: 'Run sweep' });
  private readonly stopButton = el('button', { testid: 'sweep-stop', type: 'button', textContent: 'Stop', disabled: true });
  private readonly downloadButton = el('button', { testid: 'sweep-download', type: 'button', textContent: 'Download summary.csv', disabled: true });
  private run: Run | null = null;
  private dirty = false;
  private lastRedraw = 0;
  private env: Envelope | null = null;

  constructor(body: HTMLElement) {
    const exampleSelect = el('select', { testid: 'sweep-example', ariaLabel: 'Example spec' }, ...specExamples.map((s) => el('option', { value: s.name, textContent: s.name })));
    exampleSelect.addEventListener('change', () => void this.loadExample(exampleSelect.value));
    this.runButton.addEventListener('click', () => void this.start());
    this.stopButton.addEventListener('click', () => this.stop('stopped'));
    this.downloadButton.addEventListener('click', () => this.downloadCsv());
    for (const s of [this.envelopeColumn, this.scatterMetric, this.scatterParam]) {
      s.addEventListener('change', () => {
        this.dirty = true;
        this.redraw(true);
      });
    }
    body.classList.add('sweep-body');
    body.append(
      el(
        'div',
        { className: 'sweep-controls' },
        el('label', {}, 'Example ', exampleSelect),
        this.specText,
        this.form(),
        el('div', { className: 'sweep-actions' }, el('label', {}, 'Workers ', this.workersInput), this.runButton, this.stopButton),
        this.status,
        this.error,
      ),
      el(
        'div',
        { className: 'sweep-results' },
        el('div', { className: 'sweep-plot-head' }, el('label', {}, 'Envelope of ', this.envelopeColumn)),
        this.envelopeCanvas,
        el('div', { className: 'sweep-plot-head' }, el('label', {}, 'Scatter of ', this.scatterMetric), el('label', {}, ' against ', this.scatterParam)),
        this.scatterCanvas,
        el('div', { className: 'sweep-plot-head' }, this.downloadButton),
        el('div', { className: 'sweep-table-wrap' }, this.table),
      ),
    );
    if (specExamples[0]) void this.loadExample(specExamples[0].name);
  }

  /** A form for a grid over one or two parameters; it writes the spec into the text area. */
  private form(): HTMLElement {
    const input = el('select', { testid: 'sweep-form-input', ariaLabel: 'Input file' }, ...examples.map((e) => el('option', { value: e.name, textContent: e.name })));
    const field = (id: string, label: string, value: string, size = 8) => {
      const i = el('input', { testid: `sweep-form-${id}`, value, size, ariaLabel: label });
      return { i, node: el('label', {}, `${label} `, i) };
    };
    const steps = field('steps', 'steps', '300', 5);
    const p = [0, 1].map((j) => ({
      name: field(`p${j + 1}`, `parameter ${j + 1}`, j === 0 ? '12_PReg.pcoeff[0]' : '', 22),
      from: field(`p${j + 1}-from`, 'from', j === 0 ? '18' : '', 5),
      to: field(`p${j + 1}-to`, 'to', j === 0 ? '20' : '', 5),
      num: field(`p${j + 1}-num`, 'num', j === 0 ? '5' : '', 3),
    }));
    const column = field('column', 'column', '17_Tank.PFuT', 18);
    const make = el('button', { testid: 'sweep-form-apply', type: 'button', textContent: 'Write spec' });
    make.addEventListener('click', () => {
      const params = p
        .filter((q) => q.name.i.value.trim() !== '')
        .map((q) => `  - name: ${q.name.i.value.trim()}\n    linspace: { from: ${Number(q.from.i.value)}, to: ${Number(q.to.i.value)}, num: ${Number(q.num.i.value)} }\n`)
        .join('');
      const c = column.i.value.trim();
      this.specText.value = `input: ${input.value}\nsteps: ${Number(steps.i.value)}\ngravityClock: 56114.54898148148\ncombine: factorial\nparameters:\n${params}metrics:\n  - { name: final, column: ${c}, stat: final }\n  - { name: max, column: ${c}, stat: max }\n  - { name: min, column: ${c}, stat: min }\nenvelope: [${c}]\n`;
    });
    return el(
      'details',
      { className: 'sweep-form' },
      el('summary', {}, 'Grid over one or two parameters'),
      el('div', {}, el('label', {}, 'input ', input), steps.node, column.node),
      ...p.map((q) => el('div', {}, q.name.node, q.from.node, q.to.node, q.num.node)),
      make,
    );
  }

  private async loadExample(name: string): Promise<void> {
    const ex = specExamples.find((s) => s.name === name);
    if (ex) this.specText.value = await ex.load();
  }

  /** A spec that cannot run: its errors shown, nothing started. */
  private refuse(message: string): void {
    this.showError(message);
    this.status.dataset['state'] = 'error';
    this.status.textContent = 'Not run: the spec has errors.';
  }

  private showError(message: string | null): void {
    this.error.hidden = message === null;
    this.error.textContent = message ?? '';
  }

  private async start(): Promise<void> {
    this.stop('replaced');
    this.showError(null);
    // The state changes at the click, before the input loads: no one reads the last run's 'done'.
    this.status.dataset['state'] = 'running';
    this.status.textContent = 'Starting…';
    let spec: SweepSpec;
    try {
      spec = parseSweepSpec(this.specText.value, 'spec');
    } catch (e) {
      this.refuse((e as Error).message);
      return;
    }
    const example = examples.find((e) => e.name === spec.input.slice(spec.input.lastIndexOf('/') + 1));
    if (!example) {
      this.refuse(`spec:${spec.places.input!.line}: input: "${spec.input}" is not a bundled example (${examples.map((e) => e.name).join(', ')})`);
      return;
    }
    const xml = await example.load();
    const columns = spec.envelope.length ? spec.envelope.map((e) => e.column) : [...new Set(spec.metrics.map((m) => m.column))];
    const n = Math.max(1, Math.min(64, Math.floor(Number(this.workersInput.value)) || 1));
    const run: Run = {
      spec,
      columns,
      workers: [],
      idle: [],
      governor: new FrameGovernor(n, () => this.feedIdle(run)),
      results: new Map(),
      nominal: null,
      count: 0,
      next: 0,
      nominalSent: false,
      t0: performance.now(),
      finished: false,
    };
    this.run = run;
    this.fillSelect(this.envelopeColumn, columns);
    this.fillSelect(this.scatterMetric, spec.metrics.map((m) => m.name));
    this.fillSelect(this.scatterParam, spec.parameters.map((p) => p.name));
    this.env = null;
    this.runButton.disabled = true;
    this.stopButton.disabled = false;
    this.downloadButton.disabled = true;
    const init: ToSweepWorker = { type: 'init', spec, xml, file: example.name, series: columns };
    for (let i = 0; i < n; i++) {
      const w = new Worker(new URL('./sweep-worker.ts', import.meta.url), { type: 'module' });
      run.workers.push(w);
      const feed = () => this.feed(run, w);
      w.onmessage = (e: MessageEvent<FromSweepWorker>) => {
        const m = e.data;
        if (this.run !== run) return;
        if (m.type === 'error') {
          this.showError(m.message);
          this.stop('error');
          return;
        }
        if (m.type === 'ready') {
          run.count = m.count;
          if (i === 0) this.table.replaceChildren(this.tableHead(spec), el('tbody'));
          feed();
          return;
        }
        if (m.nominal) run.nominal = m.result;
        else run.results.set(m.result.k, m.result);
        this.dirty = true;
        if (run.results.size === run.count && run.nominal) this.finish(run);
        else feed();
      };
      w.onerror = (e) => {
        this.showError(`sweep worker: ${e.message}`);
        this.stop('error');
      };
      w.postMessage(init);
    }
  }

  /** Gives worker w the next case (the nominal run first), or parks it while the governor holds it back. */
  private feed(run: Run, w: Worker): void {
    if (this.run !== run || run.finished) return;
    const busy = run.workers.length - run.idle.length;
    if (busy > run.governor.active) {
      run.idle.push(w);
      return;
    }
    if (!run.nominalSent) {
      run.nominalSent = true;
      w.postMessage({ type: 'nominal' } satisfies ToSweepWorker);
    } else if (run.next < run.count) {
      w.postMessage({ type: 'run', k: run.next++ } satisfies ToSweepWorker);
    } else run.idle.push(w);
  }

  private feedIdle(run: Run): void {
    for (const w of run.idle.splice(0)) this.feed(run, w);
  }

  private endRun(run: Run): void {
    run.finished = true;
    run.governor.dispose();
    for (const w of run.workers) w.terminate();
  }

  private finish(run: Run): void {
    this.endRun(run);
    this.runButton.disabled = false;
    this.stopButton.disabled = true;
    this.downloadButton.disabled = false;
    this.status.dataset['state'] = 'done';
    this.redraw(true);
  }

  private stop(why: 'stopped' | 'replaced' | 'error'): void {
    const run = this.run;
    if (!run || run.finished) return;
    this.endRun(run);
    this.runButton.disabled = false;
    this.stopButton.disabled = true;
    this.downloadButton.disabled = run.results.size === 0;
    this.status.dataset['state'] = why;
    this.redraw(true);
  }

  private fillSelect(s: HTMLSelectElement, values: readonly string[]): void {
    s.replaceChildren(...values.map((v) => el('option', { value: v, textContent: v })));
  }

  private tableHead(spec: SweepSpec): HTMLTableSectionElement {
    return el('thead', {}, el('tr', {}, ...summaryHeader(spec).map((h) => el('th', { scope: 'col', textContent: h }))));
  }

  private sortedResults(run: Run): CaseResult[] {
    return [...run.results.values()].sort((a, b) => a.k - b.k);
  }

  private downloadCsv(): void {
    const run = this.run;
    if (!run) return;
    download(new Blob([summaryCsv(run.spec, this.sortedResults(run).map(summaryRow))], { type: 'text/csv' }), 'summary.csv');
  }

  /** Rebuilds what changed: at most every redrawMs(cases) while results come in, at once when forced. */
  private redraw(force = false): void {
    const run = this.run;
    if (!run) return;
    const now = performance.now();
    if (!force && (!this.dirty || now - this.lastRedraw < redrawMs(run.results.size))) return;
    this.lastRedraw = now;
    if (this.dirty || !this.env) this.updateData(run);
    this.dirty = false;
    const done = run.results.size;
    const notOk = [...run.results.values()].filter((r) => r.status !== 'ok').length;
    const state = this.status.dataset['state'];
    const word = state === 'running' ? `running on ${run.governor.active} of ${run.workers.length} workers` : state ?? '';
    this.status.textContent = `${done}/${run.count} cases${notOk ? `, ${notOk} not ok` : ''} · ${((now - run.t0) / 1000).toFixed(1)} s · ${word}`;
    this.drawPlots(run);
  }

  private updateData(run: Run): void {
    const sorted = this.sortedResults(run);
    this.renderRows(sorted);
    const col = Math.max(0, run.columns.indexOf(this.envelopeColumn.value));
    const ok = sorted.filter((r) => r.status === 'ok' && r.series);
    const longest = ok.reduce<CaseResult | undefined>((a, r) => (!a || r.series!.time.length > a.series!.time.length ? r : a), undefined);
    this.env = longest ? envelope(longest.series!.time, ok.map((r) => r.series!.columns[col]!)) : null;
  }

  /** Adds the rows not shown yet, each in case order (rows already shown stay). */
  private renderRows(sorted: readonly CaseResult[]): void {
    let body = this.table.tBodies[0];
    if (!body) body = this.table.appendChild(el('tbody'));
    const rows = body.rows;
    let at = 0;
    for (const r of sorted) {
      const existing = rows[at];
      if (existing && Number(existing.dataset['k']) === r.k) {
        at++;
        continue;
      }
      const tr = el('tr', {}, ...csvCells(summaryRow(r).slice(0, -1)).map((c) => el('td', { textContent: c })));
      tr.dataset['k'] = String(r.k);
      body.insertBefore(tr, existing ?? null);
      at++;
    }
  }

  private drawPlots(run: Run): void {
    const col = Math.max(0, run.columns.indexOf(this.envelopeColumn.value));
    const nominal = run.nominal?.series ? { time: run.nominal.series.time, values: run.nominal.series.columns[col]! } : null;
    drawEnvelope(this.envelopeCanvas, run.columns[col] ?? '', this.env, nominal);
    const mi = run.spec.metrics.findIndex((m) => m.name === this.scatterMetric.value);
    const pi = run.spec.parameters.findIndex((p) => p.name === this.scatterParam.value);
    const points = mi < 0 || pi < 0 ? [] : [...run.results.values()].map((r) => ({ x: Number(r.values[pi]), y: r.metrics[mi] ?? NaN, ok: r.status === 'ok' }));
    drawScatter(this.scatterCanvas, this.scatterParam.value, this.scatterMetric.value, points);
  }

  /** Called by the panel host once per animation frame. */
  draw(): void {
    this.redraw();
  }

  resize(): void {
    this.redraw(true);
  }

  dispose(): void {
    this.stop('stopped');
  }
}

/** The Sweep panel's kind (and data-testid): Figures → Sweep… and the Panels menu open it. */
export const SWEEP_KIND = 'sweep-panel';

registerPanel({ kind: SWEEP_KIND, title: 'Sweep', menuLabel: 'Sweep…', size: { cols: 12, rows: 8 }, create: (frame) => new SweepPanel(frame.body) });
