/**
 * The MMI: wires the simulator backend (in-page worker or remote osk-sim) to the console, the
 * toolbar and run-state indicator, the menus and the workspace panels. The UI thread never
 * steps the simulation; it applies telemetry batches to a store and, once per animation frame,
 * takes one sample of what is shown and lets every panel draw that same sample.
 *
 * Data sources: the in-page simulation (kept alive while a remote one is tried or used), a
 * remote osk-sim, and result tables opened from disk. Plots belong to the source they were made
 * from; they hide while another source is shown and come back with it.
 */
import type { ColumnInfo, InstanceInfo, PhysicsName, RunnerStatus, SimToUi, UiToSim } from '../../worker/protocol.js';
import { SC_STRUCTURE_CLASS, STRUCTURE_VIEW_VARIABLES } from '../../worker/protocol.js';
import { WorkerBackend, type SimBackend } from './backend.js';
import { RemoteBackend } from './remote-backend.js';
import { CmdWindow, LogWindow } from './console.js';
import { download, isoStamp } from './download.js';
import { DEFAULT_EXAMPLE, examples } from './examples.js';
import { detectFileKind, notOskMessage } from './file-kind.js';
import { installMenus } from './menus.js';
import { onPanelKind, panelKinds, registerPanel, Workspace, type FrameSample, type PanelContext } from './panels.js';
import { PlotDialog } from './plot-dialog.js';
import { PLOT_KIND, type PlotParams, type PlotState } from './plot-panel.js';
import { parseResultTable, withUnits } from './result-table.js';
import { TelemetryStore } from './telemetry-store.js';
import { GROUND_TRACK_KIND } from './ground-track.js';
import { VIEW3D_KIND } from './view-3d.js';
import { StateControls } from './state-script.js';
import { SWEEP_KIND } from './sweep-panel.js';
import { createStudio } from './schematic/actions.js';
import { rememberedPhysics, rememberPhysics } from './physics-choice.js';

/** Panels draw a new sample at most this often; longer while frames come late (see frame()). */
const SAMPLE_MS = { min: 40, max: 400 };
/** A frame later than this after the previous one counts as late (60 Hz is 16.7 ms). */
const LATE_FRAME_MS = 22;

const byTestId = <T extends HTMLElement>(id: string): T => {
  const el = document.querySelector<T>(`[data-testid="${id}"]`);
  if (!el) throw new Error(`index.html lacks data-testid="${id}"`);
  return el;
};

/** One simulator and what the UI knows of it. */
interface Source {
  readonly backend: SimBackend;
  readonly store: TelemetryStore;
  file: string;
  instances: readonly InstanceInfo[];
  status: RunnerStatus;
  loaded: boolean;
  /** The physics profile it runs (unknown for a remote simulator that does not say). */
  physics?: PhysicsName | undefined;
}

const NO_STATUS: RunnerStatus = { state: 'NOT_RUNNING', steps: 0, timeMs: 0, realTimeFactor: 0, pacing: 'realtime' };

export class App {
  private readonly local: Source;
  private remote: Source | undefined;
  private active: Source;
  private showing: TelemetryStore;
  private lastState = '';
  private readonly plotStores = new Map<string, TelemetryStore>();
  private readonly plotStates = new Map<string, PlotState>();
  private readonly tableWaiters: ((b: Blob | undefined) => void)[] = [];
  private readonly listeners = new Set<(m: SimToUi) => void>();
  private readonly subscriptions = new Map<string, { resolve: (c: ColumnInfo) => void; reject: (e: Error) => void }>();
  private readonly workspace: Workspace;
  private readonly cmd: CmdWindow;
  private readonly log: LogWindow;
  private readonly plotDialog: PlotDialog;
  private readonly fileInput = byTestId<HTMLInputElement>('file-input');
  private readonly layoutInput = byTestId<HTMLInputElement>('layout-input');
  /** The last input loaded in the page (the physics selector reloads it). */
  private input: { readonly text: string; readonly file: string } | undefined;
  private readonly states: StateControls;
  private readonly studio: ReturnType<typeof createStudio>;
  private sample: { store: TelemetryStore; row: number; version: number; storeVersion: number } = { store: new TelemetryStore(), row: -1, version: 0, storeVersion: -1 };
  private nextSampleAt = 0;
  private sampleEvery = SAMPLE_MS.min;
  private lastFrameAt = 0;

  constructor(worker: SimBackend = new WorkerBackend(), loading?: string) {
    this.local = this.source(worker);
    this.active = this.local;
    this.showing = this.local.store;
    const consoles = document.querySelector<HTMLTemplateElement>('#console-panels')!.content;
    const cmdEl = consoles.querySelector<HTMLElement>('.cmd-window')!;
    const logEl = consoles.querySelector<HTMLElement>('.log-window')!;
    this.cmd = new CmdWindow(cmdEl.querySelector('[data-testid="cmd-output"]')!, cmdEl.querySelector('[data-testid="cmd-input"]')!, (line, id) => this.send({ type: 'command', line, id }));
    this.log = new LogWindow(logEl.querySelector('[data-testid="log"]')!, logEl.querySelector('[data-testid="log-values"]')!);
    registerPanel({ kind: 'log-window', rank: 3, title: 'Log Window', menuLabel: 'Log Window', size: { cols: 6, rows: 6 }, openAtStart: true, create: (f) => keep(f.body, logEl) });
    registerPanel({ kind: 'cmd-window', rank: 0, title: 'Cmd Window', menuLabel: 'Cmd Window', size: { cols: 6, rows: 6 }, openAtStart: true, create: (f) => keep(f.body, cmdEl) });
    this.workspace = new Workspace(byTestId('workspace'), this.panelContext());
    this.states = new StateControls({ send: (m) => this.send(m), log: (level, text) => this.log.add(level, text), panels: this.workspace });
    this.studio = createStudio({
      workspace: this.workspace,
      load: (xml, file) => this.loadText(xml, file),
      send: (msg) => this.send(msg),
      subscribe: (instance, variable) => this.subscribe(instance, variable),
      plot: (headers) => this.openPlot({ headers }),
      examples: () => Promise.all(examples.map((e) => e.load())),
      example: (name) => examples.find((e) => e.name === name)?.load(),
    });
    this.plotDialog = new PlotDialog(byTestId<HTMLDialogElement>('plot-dialog'), {
      store: () => this.showing,
      instances: () => (this.showing === this.active.store ? this.active.instances : []),
      subscribe: (instance, variable) => this.subscribe(instance, variable),
      createPlot: (headers, x) => this.openPlot(x ? { headers, x } : { headers }),
    });
    installMenus(document.querySelector('.menubar')!, {
      command: (line) => this.command(line),
      action: (name) => void this.action(name),
    });
    this.wireToolbar();
    this.wirePhysics();
    this.listExamples();
    this.listPanels();
    this.wireFiles();
    byTestId('load-error-close').addEventListener('click', () => (byTestId('load-error').hidden = true));
    this.attach(this.local);
    const first = panelKinds().filter((k) => k.openAtStart);
    for (const k of first.sort((a, b) => (a.rank ?? 100) - (b.rank ?? 100))) this.workspace.open(k.kind);
    this.updateControls();
    this.cmd.hint();
    if (loading) {
      byTestId<HTMLSelectElement>('physics').value = rememberedPhysics(loading);
      this.log.add('state', `Loading ${loading} (physics ${rememberedPhysics(loading)})…`);
    }
    else void this.loadExample(DEFAULT_EXAMPLE);
    const frame = (now: number) => {
      this.frame(now);
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  private source(backend: SimBackend): Source {
    return { backend, store: new TelemetryStore(budgetFromUrl()), file: '', instances: [], status: NO_STATUS, loaded: false };
  }

  /**
   * Takes this frame's sample (at most every sampleEvery ms) and lets every panel draw it. The
   * interval adapts to what the page manages: most of a new sample's cost is the browser's
   * (painting and compositing the changed canvases and text), so it grows while frames come
   * late and shrinks back while they are on time.
   */
  private frame(now: number): void {
    const late = now - this.lastFrameAt > LATE_FRAME_MS;
    this.lastFrameAt = now;
    // If every new sample makes its frame late, the interval settles where 1.25 · 0.99^k = 1:
    // one late frame in k + 1 ≈ 23 (4 %, so the 95th-percentile frame stays on time).
    this.sampleEvery = late ? Math.min(SAMPLE_MS.max, this.sampleEvery * 1.25) : Math.max(SAMPLE_MS.min, this.sampleEvery * 0.99);
    const store = this.showing;
    const s = this.sample;
    const changed = store !== s.store || store.version !== s.storeVersion;
    if (changed && now >= this.nextSampleAt) {
      s.store = store;
      s.row = store.length - 1;
      s.storeVersion = store.version;
      s.version++;
      this.nextSampleAt = now + this.sampleEvery;
    }
    this.workspace.draw(s as FrameSample);
    this.log.drawValues(s as FrameSample);
    this.drawHeader(s);
  }

  private headerRow = -2;
  private headerStore: TelemetryStore | undefined;
  private headerSource: Source | undefined;

  /** Mission time and step of the frame's sample (the status message's when no row is shown). */
  private drawHeader(s: FrameSample): void {
    if (s.row === this.headerRow && s.store === this.headerStore && this.active === this.headerSource) return;
    this.headerRow = s.row;
    this.headerStore = s.store;
    this.headerSource = this.active;
    const live = s.store === this.active.store && s.row >= 0;
    const timeMs = live ? s.store.times[s.row]! * 1000 : this.active.status.timeMs;
    const steps = live ? s.store.steps[s.row]! : this.active.status.steps;
    this.setText('run-state-time', timeMs > 0 ? `${isoStamp(timeMs)} UTC` : '—');
    this.setText('run-state-step', String(steps));
  }

  private panelContext(): PanelContext {
    return {
      store: () => this.showing,
      send: (msg) => this.send(msg),
      onMessage: (l) => {
        this.listeners.add(l);
        return () => this.listeners.delete(l);
      },
      command: (line) => this.command(line),
      log: (level, text) => this.log.add(level, text),
    };
  }

  private send(msg: UiToSim): void {
    this.active.backend.send(msg);
  }

  /** A console command from a menu or the toolbar: shown with its reply; focus back to the input. */
  private command(line: string): void {
    this.cmd.submit(line);
    this.cmd.focus();
  }

  private attach(src: Source): void {
    src.backend.onMessage((m) => this.receive(src, m));
  }

  private receive(src: Source, m: SimToUi): void {
    if (m.type === 'telemetry') {
      src.store.append(m.rows, m.width, m.steps, m.times, m.values);
      return;
    }
    if (m.type === 'status') {
      src.status = m.status;
      if (src === this.active) this.status(m.status);
      return;
    }
    if (m.type === 'loaded') {
      src.physics = m.physics;
      this.loaded(src, m.file, m.columns, m.instances, m.intervalMs);
      if (src === this.active) this.studio.studio.loaded(m.file);
      return;
    }
    if (m.type === 'subscribed') {
      // Also sent for a variable that already is a column (see protocol.ts).
      if (!src.store.columns.some((c) => c.model === m.column.model && c.variable === m.column.variable)) src.store.addColumn(m.column);
    }
    if (src !== this.active) {
      if (m.type === 'log' && m.level !== 'info') this.log.add(m.level, `(in-page simulator) ${m.text}`, m.source);
      return;
    }
    for (const l of this.listeners) l(m);
    switch (m.type) {
      case 'load-error':
        this.showLoadError(m.message);
        return;
      case 'reply':
        if (!this.studio.studio.reply(m.id, m.text, m.ok)) this.cmd.reply(m.id, m.text, m.ok);
        return;
      case 'log':
        this.log.add(m.level, m.text, m.source);
        return;
      case 'hold':
        this.hold(m.step, m.reached, m.message);
        return;
      case 'subscribed': {
        const key = `${m.instance}.${m.variable}`;
        this.subscriptions.get(key)?.resolve(m.column);
        this.subscriptions.delete(key);
        return;
      }
      case 'subscribe-error': {
        const key = `${m.instance}.${m.variable}`;
        this.subscriptions.get(key)?.reject(new Error(m.message));
        this.subscriptions.delete(key);
        this.log.add('warn', `Cannot subscribe to ${key}: ${m.message}`);
        return;
      }
      case 'table': {
        const waiting = this.tableWaiters.splice(0);
        if (waiting.length) waiting.forEach((w) => w(m.blob));
        else download(m.blob, resultName(m.file));
        return;
      }
      case 'state':
      case 'recording':
      case 'script-progress':
      case 'file-error':
        this.states.receive(m);
        return;
    }
  }

  private loaded(src: Source, file: string, columns: readonly ColumnInfo[], instances: readonly InstanceInfo[], intervalMs: number): void {
    src.file = file;
    src.instances = instances;
    src.loaded = true;
    src.store.reset(columns, file);
    if (src === this.active) this.cmd.setInstances(instances);
    // The old plots were made for the old columns.
    this.closePlotsOf(src.store);
    if (src !== this.active) return;
    byTestId('load-error').hidden = true;
    this.log.add('state', `Loaded ${file}: ${columns.length} logged columns`);
    const option = byTestId<HTMLSelectElement>('speed').options[0]!;
    option.textContent = intervalMs > 0 ? `input interval (${intervalMs} ms/step)` : 'input interval (none: fast)';
    this.hold(null, false);
    this.states.reset();
    this.show(src.store);
    this.subscribeStructure(columns, instances);
    this.updateControls();
    void this.restorePlots(src, loadPlotLayout(file));
  }

  /** Opens saved plots on the source's data, subscribing the variables the input does not log. */
  private async restorePlots(src: Source, plots: readonly SavedPlot[]): Promise<void> {
    for (const p of plots) {
      const missing = p.columns.filter((c) => !src.store.columns.some((x) => x.header === c.header));
      try {
        await Promise.all(missing.map((c) => this.subscribe(c.model, c.variable)));
      } catch {
        continue;
      }
      if (src.store !== this.showing) return;
      const { headers, x, time, logY } = p;
      this.openPlot({ headers, ...(x ? { x } : {}), ...(time ? { time } : {}), ...(logY ? { logY } : {}) });
    }
  }

  /** The plots of the shown simulator, kept per input file (localStorage). */
  private savePlots(): void {
    const src = this.active;
    if (this.showing !== src.store || !src.file) return;
    savePlotLayout(src.file, this.plotsOf(src.store));
  }

  private plotsOf(store: TelemetryStore): SavedPlot[] {
    return [...this.plotStores]
      .filter(([key, s]) => s === store && this.plotStates.has(key))
      .map(([key]) => {
        const st = this.plotStates.get(key)!;
        const headers = [...st.headers, ...(st.x ? [st.x] : [])];
        const columns = headers.map((h) => store.columns.find((c) => c.header === h)).filter((c): c is ColumnInfo => !!c).map(({ header, model, variable }) => ({ header, model, variable }));
        return { ...st, columns };
      });
  }

  /** The ground track and 3D view need the structure's state; subscribe what is not logged. */
  private subscribeStructure(columns: readonly ColumnInfo[], instances: readonly InstanceInfo[]): void {
    const structure = instances.find((i) => i.className === SC_STRUCTURE_CLASS);
    if (!structure) return;
    const logged = new Set(columns.map((c) => c.variable.toUpperCase()));
    for (const v of STRUCTURE_VIEW_VARIABLES) {
      if (!logged.has(v.toUpperCase()) && structure.variables.some((x) => x.name === v)) this.subscribe(structure.name, v).catch(() => {});
    }
  }

  private subscribe(instance: string, variable: string): Promise<ColumnInfo> {
    return new Promise((resolve, reject) => {
      this.subscriptions.set(`${instance}.${variable}`, { resolve, reject });
      this.send({ type: 'subscribe', instance, variable });
    });
  }

  /** Status messages come many times a second at full speed: only what changed is written. */
  private status(s: RunnerStatus): void {
    const state = s.error ? 'ERROR' : s.state;
    this.setText('run-state-rtf', s.state === 'RUNNING' ? `${s.realTimeFactor.toFixed(1)}×` : '—');
    const speed = byTestId<HTMLSelectElement>('speed');
    if (speed.value !== s.pacing) speed.value = s.pacing;
    if (this.showing !== this.active.store || this.active.store.length === 0) this.headerRow = -2;
    if (state !== this.lastState) {
      this.lastState = state;
      const pill = byTestId('run-state-state');
      pill.textContent = state;
      pill.dataset['state'] = state;
      this.log.add(s.error ? 'error' : 'state', s.error ? `Run ended: ${s.error}` : `Run state: ${state} (step ${s.steps})`);
      // "Held at step N." is news until the run goes on.
      const note = byTestId('stop-at-note');
      if (state === 'RUNNING' && note.dataset['kind'] !== 'set') note.textContent = byTestId<HTMLInputElement>('stop-at').value ? `holds after step ${byTestId<HTMLInputElement>('stop-at').value}` : '';
      this.updateControls();
    }
  }

  private readonly shown = new Map<string, string>();

  private setText(id: string, text: string): void {
    if (this.shown.get(id) === text) return;
    this.shown.set(id, text);
    byTestId(id).textContent = text;
  }

  /** The hold field shows the hold in force; the note beside it says what happened to it. */
  private hold(step: number | null, reached: boolean, message?: string): void {
    const field = byTestId<HTMLInputElement>('stop-at');
    field.value = step === null ? '' : String(step);
    field.dataset['hold'] = field.value;
    const note = byTestId('stop-at-note');
    note.textContent = message ?? (step === null ? '' : `holds after step ${step}`);
    note.dataset['kind'] = reached ? 'reached' : message && !reached ? 'refused' : 'set';
    if (message) this.log.add(reached ? 'state' : 'warn', message);
  }

  /** Enables what the state and the backend allow; a disabled control's tooltip says why. */
  private updateControls(): void {
    const src = this.active;
    const state = src.status.error ? 'ERROR' : src.status.state;
    const can = src.backend.can;
    const set = (id: string, enabled: boolean, why: string) => {
      const el = byTestId<HTMLButtonElement | HTMLInputElement | HTMLSelectElement>(id);
      el.disabled = !enabled;
      const label = el.closest('label') ?? el;
      if (!el.dataset['tip']) el.dataset['tip'] = label.title;
      label.title = enabled ? el.dataset['tip']! : why;
    };
    const remote = 'Not available with a remote simulator: ';
    set('tool-run', src.loaded && state === 'NOT_RUNNING', src.loaded ? `The run has started (${state})` : 'No input loaded yet');
    set('tool-stop', state === 'RUNNING', 'The simulation is not running');
    set('tool-resume', state === 'PAUSED', 'The run is not held');
    set('tool-step', can.step && src.loaded && state !== 'FINISHED' && state !== 'ERROR', can.step ? 'The run has finished' : `${remote}osk-sim steps on its own`);
    set('speed', can.pacing, `${remote}its pacing is set by osk-sim's --fast flag`);
    set('stop-at', can.hold, `${remote}osk-sim --steps N sets where it ends`);
    set('menu-results-table', can.table, `${remote}osk-sim writes the table to its own output file`);
  }

  private async action(name: string): Promise<void> {
    if (name.startsWith('example:')) return this.loadExample(name.slice('example:'.length));
    if (name.startsWith('panel:')) {
      this.workspace.open(name.slice('panel:'.length));
      return;
    }
    if (this.states.action(name)) return;
    switch (name) {
      case 'open-input':
      case 'open-table':
        this.fileInput.click();
        return;
      case 'show-live':
        this.show(this.active.store);
        return;
      case 'plot':
        this.plotDialog.open();
        return;
      case 'ground-track':
        this.workspace.open(GROUND_TRACK_KIND);
        return;
      case 'view-3d':
        this.workspace.open(VIEW3D_KIND);
        return;
      case 'sweep':
        this.workspace.open(SWEEP_KIND);
        return;
      case 'step':
        this.send({ type: 'step' });
        return;
      case 'download-table':
        this.send({ type: 'get-table' });
        return;
      case 'download-log':
        download(new Blob([this.log.text()], { type: 'text/plain' }), 'osk-sim.log');
        return;
      case 'reset-layout':
        this.workspace.resetLayout();
        return;
      case 'save-plots':
        this.downloadPlotLayout();
        return;
      case 'load-plots':
        this.layoutInput.click();
        return;
      case 'connect':
        return this.connect();
      case 'use-worker':
        return this.useLocal();
      default:
        this.studio.action(name);
    }
  }

  private async loadExample(name: string): Promise<void> {
    const ex = examples.find((e) => e.name === name);
    if (!ex) {
      this.log.add('error', `The bundled example ${name} is missing from work/`);
      return;
    }
    this.useLocal();
    this.loadText(await ex.load(), name);
  }

  /** A file's kind is told by its content: an input goes to the simulator, a table is shown. */
  private loadText(text: string, file: string): void {
    const kind = detectFileKind(text);
    if (kind.kind === 'other') return this.showLoadError(notOskMessage(file, kind.what));
    if (kind.kind === 'input') {
      if (!this.active.backend.can.load) {
        this.showLoadError(`${file}: the remote simulator loads its input on its own command line; use Simulator → "Use the in-page simulator" to load files here.`);
        return;
      }
      const physics = rememberedPhysics(file);
      byTestId<HTMLSelectElement>('physics').value = physics;
      this.input = { text, file };
      this.studio.studio.inputLoading(text, file);
      this.log.add('state', `Loading ${file} (physics ${physics})…`);
      this.send({ type: 'load', xml: text, file, physics });
      return;
    }
    try {
      const t = parseResultTable(text, file);
      const table = new TelemetryStore();
      table.load(withUnits(t.columns, this.local.instances), file, t.times, t.values);
      this.log.add('state', `Opened result table ${file}: ${t.columns.length} columns, ${t.times.length} rows`);
      byTestId('load-error').hidden = true;
      this.show(table);
    } catch (e) {
      this.showLoadError((e as Error).message);
    }
  }

  /** Every load error is shown in the banner and goes to the Log Window. */
  private showLoadError(message: string): void {
    byTestId('load-error-message').textContent = message;
    byTestId('load-error').hidden = false;
    this.log.add('error', message);
  }

  private show(store: TelemetryStore): void {
    // A table's plots close when it is left (nothing shows it again); a simulator's hide.
    const left = this.showing;
    if (left !== store && left !== this.local.store && left !== this.remote?.store) this.closePlotsOf(left);
    this.showing = store;
    // The next frame samples the newly shown data at once, whatever the sample interval.
    this.nextSampleAt = 0;
    for (const [key, s] of this.plotStores) this.workspace.setHidden(key, s !== store);
    this.updateSource();
  }

  private closePlotsOf(store: TelemetryStore): void {
    for (const [key, s] of [...this.plotStores]) {
      if (s !== store) continue;
      this.workspace.close(key);
      this.plotStores.delete(key);
      this.plotStates.delete(key);
    }
  }

  private updateSource(): void {
    const el = byTestId('source');
    const src = this.active;
    const physics = src.physics ? ` · physics ${src.physics}` : '';
    el.textContent = this.showing === src.store ? `${src.file || '—'}${physics} · ${src.backend.label}` : `result table ${this.showing.source} (no simulation)`;
  }

  private openPlot(state: PlotState): void {
    const store = this.showing;
    const live = store === this.active.store && this.active.backend.can.table;
    let key = '';
    const params: PlotParams = {
      ...state,
      store,
      onChange: (st) => {
        if (!key) return;
        this.plotStates.set(key, st);
        this.savePlots();
      },
      ...(live ? { fullTable: () => this.fetchTable() } : {}),
    };
    key = this.workspace.open<PlotParams>(PLOT_KIND, params);
    this.plotStates.set(key, state);
    this.plotStores.set(key, store);
    this.savePlots();
    this.workspace.focus(key);
    this.watchClose(key);
  }

  /** A plot closed by its × leaves the saved layout too. */
  private watchClose(key: string): void {
    const root = document.querySelector(`[data-testid="${key}"]`);
    root?.querySelector(`[data-testid="${key}-close"]`)?.addEventListener('click', () => {
      this.plotStores.delete(key);
      this.plotStates.delete(key);
      this.savePlots();
    });
  }

  /** The simulator's result table so far (for a full-resolution CSV). */
  private fetchTable(): Promise<Blob | undefined> {
    return new Promise((resolve) => {
      this.tableWaiters.push(resolve);
      this.send({ type: 'get-table' });
    });
  }

  private downloadPlotLayout(): void {
    const plots = this.plotsOf(this.showing);
    const name = (this.showing === this.active.store ? this.active.file : this.showing.source) || 'plots';
    const json = JSON.stringify({ format: PLOT_LAYOUT_FORMAT, file: name, plots }, null, 2);
    download(new Blob([json + '\n'], { type: 'application/json' }), `${name.replace(/\.[^.]*$/, '')}-plots.json`);
  }

  private applyPlotLayout(text: string, file: string): void {
    const plots = parsePlotLayout(text);
    if (!plots) return this.showLoadError(`${file} is not a plot layout (JSON with "format": "${PLOT_LAYOUT_FORMAT}").`);
    this.closePlotsOf(this.showing);
    const src = this.showing === this.active.store ? this.active : undefined;
    if (src) void this.restorePlots(src, plots);
    else for (const p of plots) this.openPlot(p);
    this.log.add('state', `Plot layout ${file}: ${plots.length} plots`);
  }

  private connect(): void {
    const dialog = byTestId<HTMLDialogElement>('connect-dialog');
    byTestId('connect-origin').textContent = location.origin;
    dialog.returnValue = '';
    dialog.onclose = () => {
      if (dialog.returnValue !== 'ok') return;
      const url = byTestId<HTMLInputElement>('connect-url').value;
      this.remote?.backend.close();
      // The in-page simulation keeps running (or waiting) behind it; a failed connection
      // brings it back as it was.
      const remote = this.source(new RemoteBackend(url, () => this.remoteFailed(remote)));
      remote.file = url;
      this.remote = remote;
      this.active = remote;
      this.attach(remote);
      this.lastState = '';
      this.status(remote.status);
      this.show(remote.store);
    };
    dialog.showModal();
  }

  private remoteFailed(src: Source): void {
    if (this.active !== src) return;
    this.log.add('warn', 'Back to the in-page simulator.');
    this.useLocal();
  }

  private useLocal(): void {
    if (this.active === this.local) return;
    const remote = this.remote;
    this.remote = undefined;
    this.active = this.local;
    if (remote) {
      remote.backend.close();
      this.closePlotsOf(remote.store);
    }
    this.lastState = '';
    this.cmd.setInstances(this.local.instances);
    this.status(this.local.status);
    this.show(this.local.store);
  }

  private listExamples(): void {
    byTestId('menu-examples').replaceChildren(
      ...examples.map((ex) => menuItem(`example:${ex.name}`, `menu-example-${ex.name}`, ex.name)),
    );
  }

  /** Every registered panel kind with a menu label, as it registers. */
  private listPanels(): void {
    const list = byTestId('menu-panels-list');
    list.append(
      document.createElement('hr'),
      menuItem('save-plots', 'menu-panels-save-plots', 'Save plot layout (JSON)'),
      menuItem('load-plots', 'menu-panels-load-plots', 'Load plot layout…'),
      menuItem('reset-layout', 'menu-panels-reset', 'Reset the panel layout'),
    );
    onPanelKind((k) => {
      if (k.menuLabel) list.insertBefore(menuItem(`panel:${k.kind}`, `menu-panel-${k.kind}`, k.menuLabel), list.querySelector('hr'));
    });
  }

  /** The physics selector: remembered per input file; a change reloads the input with it. */
  private wirePhysics(): void {
    const sel = byTestId<HTMLSelectElement>('physics');
    sel.addEventListener('change', () => {
      const input = this.input;
      const file = input?.file ?? this.local.file;
      if (!file) return;
      rememberPhysics(file, sel.value);
      // The default example is loaded by main.ts before the App exists: reload it by name.
      if (input) this.loadText(input.text, input.file);
      else void this.loadExample(file);
    });
  }

  private wireToolbar(): void {
    const bar = byTestId('toolbar');
    bar.addEventListener('click', (e) => {
      const b = (e.target as HTMLElement).closest<HTMLButtonElement>('button');
      if (!b || b.disabled) return;
      if (b.dataset['command']) this.command(b.dataset['command']);
      else if (b.dataset['action']) void this.action(b.dataset['action']);
    });
    const sel = byTestId<HTMLSelectElement>('speed');
    sel.addEventListener('change', () => this.send({ type: 'set-pacing', pacing: sel.value === 'fast' ? 'fast' : 'realtime' }));
    const hold = byTestId<HTMLInputElement>('stop-at');
    const apply = () => {
      const text = hold.value.trim();
      if (text === '') return this.send({ type: 'stop-at', step: null });
      const step = Number(text);
      if (Number.isInteger(step) && step > 0) return this.send({ type: 'stop-at', step });
      this.hold(hold.dataset['hold'] ? Number(hold.dataset['hold']) : null, false, `Hold at step: "${text}" is not a whole number of steps above 0.`);
    };
    hold.addEventListener('change', apply);
    // Enter applies even when the value did not change (the same hold again, after it was reached).
    hold.addEventListener('keydown', (e) => {
      if (e.key === 'Enter' && hold.value === hold.dataset['hold']) apply();
    });
  }

  private wireFiles(): void {
    const read = async (f: File) => this.loadText(await f.text(), f.name);
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      if (f) void read(f);
      this.fileInput.value = '';
    });
    this.layoutInput.addEventListener('change', () => {
      const f = this.layoutInput.files?.[0];
      if (f) void f.text().then((t) => this.applyPlotLayout(t, f.name));
      this.layoutInput.value = '';
    });
    const overlay = byTestId('drop-overlay');
    document.addEventListener('dragover', (e) => {
      if (!e.dataTransfer?.types.includes('Files')) return;
      e.preventDefault();
      overlay.hidden = false;
    });
    document.addEventListener('dragleave', (e) => {
      if (!e.relatedTarget) overlay.hidden = true;
    });
    document.addEventListener('drop', (e) => {
      const f = e.dataTransfer?.files[0];
      if (!f) return;
      e.preventDefault();
      overlay.hidden = true;
      void read(f);
    });
  }
}

/** A console panel: the element outlives the panel, so closing and reopening keeps its text. */
function keep(body: HTMLElement, el: HTMLElement) {
  body.append(el);
  return { draw() {}, resize() {}, dispose: () => el.remove() };
}

function menuItem(action: string, testId: string, label: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.setAttribute('role', 'menuitem');
  b.dataset['action'] = action;
  b.dataset['testid'] = testId;
  b.textContent = label;
  return b;
}

/** `?telemetry-budget=N`: values the page keeps per simulation (small devices, and tests of thinning). */
function budgetFromUrl(): number | undefined {
  const n = Number(new URLSearchParams(location.search).get('telemetry-budget'));
  return Number.isInteger(n) && n > 0 ? n : undefined;
}

const PLOT_LAYOUT_FORMAT = 'osk-web plot layout 1';
const PLOTS_KEY = 'osk-web.plots.';

/** A plot as saved: its state and the columns' identities (to subscribe them again). */
interface SavedPlot extends PlotState {
  readonly columns: readonly { readonly header: string; readonly model: string; readonly variable: string }[];
}

function parsePlotLayout(text: string): SavedPlot[] | undefined {
  try {
    const v = JSON.parse(text) as { format?: unknown; plots?: unknown };
    if (v.format !== PLOT_LAYOUT_FORMAT || !Array.isArray(v.plots)) return undefined;
    const ok = (p: unknown): p is SavedPlot => {
      const q = p as SavedPlot;
      return !!q && Array.isArray(q.headers) && q.headers.every((h) => typeof h === 'string') && Array.isArray(q.columns);
    };
    return v.plots.every(ok) ? v.plots : undefined;
  } catch {
    return undefined;
  }
}

function loadPlotLayout(file: string): SavedPlot[] {
  try {
    return parsePlotLayout(localStorage.getItem(PLOTS_KEY + file) ?? '') ?? [];
  } catch {
    return [];
  }
}

function savePlotLayout(file: string, plots: readonly SavedPlot[]): void {
  try {
    localStorage.setItem(PLOTS_KEY + file, JSON.stringify({ format: PLOT_LAYOUT_FORMAT, file, plots }));
  } catch {
    // Storage denied: the plots are not kept.
  }
}

/** Rocket-Stage-Simulation.xml → Rocket-Stage-Simulation-result.txt */
function resultName(file: string): string {
  const base = file.slice(file.lastIndexOf('/') + 1).replace(/\.xml$/i, '');
  return `${base}-result.txt`;
}

