/**
 * The input being looked at and edited, shared by the schematic and the input editor: its
 * text is the one source (the schematic is redrawn from it, the palette and drag-to-connect
 * edit it, the editor shows it), checked and laid out by the tools worker a moment after every
 * change. Apply loads it into the simulator; Download saves it; leaving the page with changes
 * that were neither is asked about.
 */
import type { ColumnInfo, UiToSim } from '../../../worker/protocol.js';
import { addConnection, addModel, connectionNames, liveQuantities, modelNames, newSystemXml, removeConnection, removeModel, uniqueName } from '../../../worker/protocol.js';
import type { Workspace } from '../panels.js';
import { download } from '../download.js';
import type { Diagnostic, LaidOutDiagram } from '../../../worker/protocol.js';
import { ToolsClient, type CatalogueResult } from './tools-client.js';

/** What the studio needs from the app. */
export interface StudioHost {
  readonly workspace: Workspace;
  /** Loads an input into the simulator, as File → Open does. */
  load(xml: string, file: string): void;
  send(msg: UiToSim): void;
  subscribe(instance: string, variable: string): Promise<ColumnInfo>;
  plot(headers: readonly string[]): void;
  /** The bundled example inputs (palette components take their first values from them). */
  examples(): Promise<string[]>;
  /** A bundled example by file name (the page's first input is loaded before the app starts). */
  example(name: string): Promise<string> | undefined;
}

/** The latest check of the text and the latest diagram drawn from it (which comes a little later). */
export interface Analysis {
  readonly diagnostics: readonly Diagnostic[];
  readonly diagram?: LaidOutDiagram;
  /** The text these are about. */
  readonly text: string;
}

export type TextOrigin = 'load' | 'editor' | 'schematic';

export interface Reply {
  readonly text: string;
  readonly ok: boolean;
}

/** Typing pauses this long before a check: short, as a check should be on screen within a second. */
const ANALYSE_DELAY_MS = 60;
/** Command ids of the studio, apart from the Cmd Window's. */
const FIRST_ID = 1_000_000_000;

export class Studio {
  /** Checks in one worker, layouts in another: a check never waits for a layout. */
  private readonly checker = new ToolsClient();
  private readonly layouter = new ToolsClient();
  private layoutBusy = false;
  text = '';
  file = '';
  /** The text as last loaded or downloaded: the edits since are unsaved. */
  private saved = '';
  /** The text the simulator runs (live values belong to it). */
  loadedText: string | undefined;
  analysis: Analysis | undefined;
  private catalogueResult: Promise<CatalogueResult> | undefined;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private nextId = FIRST_ID;
  private readonly replies = new Map<number, (r: Reply) => void>();
  private readonly textListeners = new Set<(origin: TextOrigin) => void>();
  private readonly analysisListeners = new Set<(a: Analysis) => void>();
  private readonly loadedListeners = new Set<() => void>();
  private pendingLoad: string | undefined;

  constructor(readonly host: StudioHost) {
    window.addEventListener('beforeunload', (e) => {
      if (this.dirty) e.preventDefault();
    });
  }

  get dirty(): boolean {
    return this.text !== this.saved;
  }

  catalogue(): Promise<CatalogueResult> {
    return (this.catalogueResult ??= this.host.examples().then((ex) => this.checker.catalogue(ex)));
  }

  /** The app is loading an input (opened, an example, or Apply): it becomes the document unless edits would be lost. */
  inputLoading(text: string, file: string): void {
    this.pendingLoad = text;
    if (this.dirty && text !== this.text) return;
    this.file = file;
    this.saved = text;
    this.setText(text, 'load');
  }

  /** The simulator loaded the input last sent. */
  loaded(file: string): void {
    if (this.pendingLoad === undefined) {
      void this.host.example(file)?.then((text) => {
        this.inputLoading(text, file);
        this.loaded(file);
      });
      return;
    }
    this.loadedText = this.pendingLoad;
    for (const l of this.loadedListeners) l();
  }

  /** Whether the live values are those of the document (it is what runs). */
  get live(): boolean {
    return this.loadedText !== undefined && this.loadedText === this.text;
  }

  setText(text: string, origin: TextOrigin): void {
    if (text === this.text && origin !== 'load') return;
    this.text = text;
    for (const l of this.textListeners) l(origin);
    clearTimeout(this.timer);
    // Checked and laid out only while a panel shows the analysis (see onAnalysis).
    if (this.analysisListeners.size) this.timer = setTimeout(() => this.analyse(), origin === 'load' ? 0 : ANALYSE_DELAY_MS);
  }

  private analyse(): void {
    const text = this.text;
    // The layout starts after the check, so that the two do not share the CPU.
    void this.checker.check(text, this.file || 'input.xml').then((diagnostics) => {
      if (text === this.text) this.publish({ diagnostics, text, ...(this.analysis?.diagram && { diagram: this.analysis.diagram }) });
      void this.layout();
    });
  }

  /** One layout at a time; when it ends, the newest text is laid out if it changed meanwhile. */
  private async layout(): Promise<void> {
    if (this.layoutBusy) return;
    this.layoutBusy = true;
    let diagram: LaidOutDiagram | undefined;
    let text: string;
    do {
      text = this.text;
      diagram = await this.layouter.layout(text, this.file || 'input.xml');
    } while (text !== this.text);
    this.layoutBusy = false;
    const a = this.analysis;
    if (diagram) this.publish({ diagnostics: a?.text === text ? a.diagnostics : [], text, diagram });
  }

  private publish(a: Analysis): void {
    this.analysis = a;
    for (const l of this.analysisListeners) l(a);
  }

  onText(l: (origin: TextOrigin) => void): () => void {
    this.textListeners.add(l);
    return () => this.textListeners.delete(l);
  }

  /** Listens to the analysis; the first listener has the text analysed if it was not yet. */
  onAnalysis(l: (a: Analysis) => void): () => void {
    this.analysisListeners.add(l);
    if (this.text && this.analysis?.text !== this.text) {
      clearTimeout(this.timer);
      this.timer = setTimeout(() => this.analyse(), 0);
    }
    return () => this.analysisListeners.delete(l);
  }

  onLoaded(l: () => void): () => void {
    this.loadedListeners.add(l);
    return () => this.loadedListeners.delete(l);
  }

  apply(): void {
    this.host.load(this.text, this.file || 'input.xml');
  }

  download(): void {
    download(new Blob([this.text], { type: 'application/xml' }), this.file.slice(this.file.lastIndexOf('/') + 1) || 'input.xml');
    this.saved = this.text;
    for (const l of this.textListeners) l('load');
  }

  newSystem(): void {
    this.file = 'new-system.xml';
    this.saved = '';
    this.setText(newSystemXml(), 'schematic');
  }

  /** Sends a command; the reply comes back here, not to the Cmd Window. */
  command(line: string): Promise<Reply> {
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.replies.set(id, resolve);
      this.host.send({ type: 'command', line, id });
    });
  }

  /** Takes a reply that belongs to the studio. */
  reply(id: number, text: string, ok: boolean): boolean {
    const r = this.replies.get(id);
    if (!r) return false;
    this.replies.delete(id);
    r({ text, ok });
    return true;
  }

  // ---- building by hand ------------------------------------------------------------------

  async addComponent(className: string): Promise<string> {
    const { bodies } = await this.catalogue();
    const simple = className.slice(className.lastIndexOf('.') + 1);
    const names = [...modelNames(this.text).keys()];
    const name = uniqueName(names, `${String(names.length).padStart(2, '0')}_${simple.replace(/T1$/, '')}`);
    this.setText(addModel(this.text, { name, className, body: bodies[className] ?? '', logged: liveQuantities(simple).logged }), 'schematic');
    return name;
  }

  connect(from: { model: string; port: string }, to: { model: string; port: string }, portClass: string, variables: readonly string[] = []): void {
    const taken = connectionNames(this.text);
    const name = uniqueName(taken, `${String(taken.length).padStart(2, '0')}_${from.model}-${to.model}`);
    this.setText(addConnection(this.text, { name, className: portClass, from, to, variables }), 'schematic');
  }

  removeComponent(name: string): void {
    this.setText(removeModel(this.text, name), 'schematic');
  }

  removeLine(name: string): void {
    this.setText(removeConnection(this.text, name), 'schematic');
  }
}
