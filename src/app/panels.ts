/**
 * Panels and the workspace they live in.
 *
 * Adding a panel is one call in the panel's own file (and one `import './my-panel.js'` in
 * main.ts); no other panel or app file changes:
 *
 *   registerPanel({
 *     kind: 'sweep',                        // unique; the panel's data-testid is the kind
 *     title: 'Sweep',
 *     menuLabel: 'Sweep…',                  // listed in the Panels menu (testid menu-panel-<kind>)
 *     size: { cols: 12, rows: 6 },          // default span on the 24 × 12 grid of one screen
 *     create: (frame, ctx) => new SweepPanel(frame, ctx),
 *   });
 *
 * `create` builds the panel inside `frame.body`; `ctx` (PanelContext) is everything the app
 * offers: the data shown, the simulator's messages, commands, the log. A panel's `draw` is
 * called once per animation frame with the frame's telemetry sample (the same one for every
 * panel, so all agree on the time); `resize` when its box changes; `dispose` when it closes.
 * Kinds that are `multiple` open a new instance each time (plots), the others at most once.
 *
 * The workspace is a grid of 24 columns and rows of 1/12 of its height: a panel spans whole
 * cells (drag its corner to resize), moves by dragging its title onto another panel (it goes
 * before or after it), maximises with ⤢ or a double-click on its title, and the layout is kept
 * in localStorage. Below 760 px the panels stack, one per row, at full width.
 */
import { button } from './dom.js';
import type { LogLevel, SimToUi, UiToSim } from '../../worker/protocol.js';
import type { TelemetryStore } from './telemetry-store.js';

/** What every panel draws in one animation frame. */
export interface FrameSample {
  readonly store: TelemetryStore;
  /** The row drawn this frame (the latest at the frame's start), −1 when there is none. */
  readonly row: number;
  /** Changes whenever the sample or the store's contents change. */
  readonly version: number;
}

export interface Panel {
  /** Draws what changed since the last call (cheap when nothing did). */
  draw(sample: FrameSample): void;
  resize(width: number, height: number): void;
  dispose(): void;
}

export interface PanelFrame {
  readonly root: HTMLElement;
  readonly body: HTMLElement;
  /** The key the panel is registered under (its kind, or kind-n for `multiple` kinds). */
  readonly key: string;
  setTitle(title: string): void;
  /** Adds a title-bar button. */
  addTool(label: string, testId: string, title: string, onClick: () => void): HTMLButtonElement;
}

/** The app's services, as a panel sees them. */
export interface PanelContext {
  /** The data shown (the live simulation or an opened result table). */
  store(): TelemetryStore;
  /** Sends a message to the simulator (worker/protocol.ts). */
  send(msg: UiToSim): void;
  /** Listens to the simulator's messages; returns the function that stops listening. */
  onMessage(listener: (msg: SimToUi) => void): () => void;
  /** Runs a console command as if typed (it shows in the Cmd Window with its reply). */
  command(line: string): void;
  log(level: LogLevel | 'state', text: string): void;
}

export interface PanelSize {
  readonly cols: number;
  readonly rows: number;
}

export interface PanelKind<P = unknown> {
  readonly kind: string;
  readonly title: string;
  readonly menuLabel?: string;
  readonly size: PanelSize;
  readonly multiple?: boolean;
  /** Whether the default layout opens it. */
  readonly openAtStart?: boolean;
  /** Place in the default layout (lower first; default 100). */
  readonly rank?: number;
  create(frame: PanelFrame, ctx: PanelContext, params: P): Panel;
}

const kinds = new Map<string, PanelKind<never>>();
const registered: ((k: PanelKind<never>) => void)[] = [];

/** Registers a kind of panel (see the top of this file). */
export function registerPanel<P>(kind: PanelKind<P>): void {
  if (kinds.has(kind.kind)) throw new Error(`panel kind "${kind.kind}" is registered twice`);
  kinds.set(kind.kind, kind as PanelKind<never>);
  for (const listener of registered) listener(kind as PanelKind<never>);
}

export function panelKinds(): readonly PanelKind<never>[] {
  return [...kinds.values()];
}

/** Calls `listener` for every kind registered so far and from now on. */
export function onPanelKind(listener: (k: PanelKind<never>) => void): void {
  registered.push(listener);
  kinds.forEach((k) => listener(k));
}

export const GRID_COLS = 24;
const GRID_ROWS = 12;
const NARROW = '(max-width: 760px)';
const STORAGE_KEY = 'osk-web.layout';

interface Entry {
  readonly key: string;
  readonly kind: string;
  readonly frame: PanelFrame;
  readonly panel: Panel;
  readonly observer: ResizeObserver;
  size: PanelSize;
}

interface SavedLayout {
  readonly order: readonly string[];
  readonly sizes: Readonly<Record<string, PanelSize>>;
}

export class Workspace {
  private readonly entries: Entry[] = [];
  private counters = new Map<string, number>();
  private saved: SavedLayout = loadLayout();

  constructor(
    private readonly root: HTMLElement,
    private readonly ctx: PanelContext,
  ) {
    const fit = () => root.style.setProperty('--row-unit', `${Math.max(28, (root.clientHeight - (GRID_ROWS - 1) * 6) / GRID_ROWS)}px`);
    new ResizeObserver(fit).observe(root);
    fit();
    document.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') this.root.querySelector('.panel.maximised')?.classList.remove('maximised');
    });
  }

  has(key: string): boolean {
    return this.entries.some((e) => e.key === key);
  }

  keys(): string[] {
    return this.entries.map((e) => e.key);
  }

  focus(key: string): void {
    const root = this.entries.find((e) => e.key === key)?.frame.root;
    root?.scrollIntoView({ block: 'nearest' });
    root?.focus();
  }

  /** Opens a panel of a registered kind (or focuses the open one); returns its key. */
  open<P>(kindName: string, params?: P): string {
    const kind = kinds.get(kindName) as PanelKind<P> | undefined;
    if (!kind) throw new Error(`no panel kind "${kindName}" is registered`);
    if (!kind.multiple && this.has(kind.kind)) {
      this.focus(kind.kind);
      return kind.kind;
    }
    const n = (this.counters.get(kind.kind) ?? 0) + 1;
    this.counters.set(kind.kind, n);
    const key = kind.multiple ? `${kind.kind}-${n}` : kind.kind;
    const size = this.saved.sizes[key] ?? kind.size;
    const frame = this.makeFrame(key, kind.title);
    this.place(frame.root, key);
    const entry: Entry = { key, kind: kind.kind, frame, size, panel: undefined as unknown as Panel, observer: undefined as unknown as ResizeObserver };
    this.applySize(entry);
    const panel = kind.create(frame, this.ctx, params as P);
    frame.addTool('⤢', `${key}-maximise`, `Maximise ${kind.title} (Esc restores)`, () => this.toggleMaximised(key));
    frame.addTool('×', `${key}-close`, `Close ${kind.title}`, () => this.close(key));
    const observer = new ResizeObserver(() => panel.resize(frame.body.clientWidth, frame.body.clientHeight));
    observer.observe(frame.body);
    this.entries.push(Object.assign(entry, { panel, observer }));
    return key;
  }

  close(key: string): void {
    const i = this.entries.findIndex((e) => e.key === key);
    if (i < 0) return;
    const [e] = this.entries.splice(i, 1);
    e!.observer.disconnect();
    e!.panel.dispose();
    e!.frame.root.remove();
  }

  /** Closes the panels whose key matches (the plots, when the data source changes). */
  closeWhere(test: (key: string) => boolean): void {
    for (const e of [...this.entries]) if (test(e.key)) this.close(e.key);
  }

  /** Hides a panel without closing it (a plot of a data source not shown now). */
  setHidden(key: string, hidden: boolean): void {
    const e = this.entries.find((x) => x.key === key);
    if (e) e.frame.root.hidden = hidden;
  }

  /** Forgets the saved layout and puts the open panels back in their default order and size. */
  resetLayout(): void {
    this.saved = { order: [], sizes: {} };
    try {
      localStorage.removeItem(STORAGE_KEY);
    } catch {
      // Nothing was kept.
    }
    const rank = (k: string) => kinds.get(k)?.rank ?? 100;
    const sorted = [...this.entries].sort((a, b) => rank(a.kind) - rank(b.kind) || this.entries.indexOf(a) - this.entries.indexOf(b));
    for (const e of sorted) {
      e.size = kinds.get(e.kind)!.size;
      this.applySize(e);
      this.root.append(e.frame.root);
    }
  }

  draw(sample: FrameSample): void {
    for (let i = 0; i < this.entries.length; i++) {
      const e = this.entries[i]!;
      if (!e.frame.root.hidden) e.panel.draw(sample);
    }
  }

  toggleMaximised(key: string): void {
    const root = this.entries.find((e) => e.key === key)?.frame.root;
    if (!root) return;
    const on = !root.classList.contains('maximised');
    this.root.querySelectorAll('.panel.maximised').forEach((p) => p.classList.remove('maximised'));
    root.classList.toggle('maximised', on);
  }

  /** Puts a new panel where the saved layout had it, else at the end. */
  private place(root: HTMLElement, key: string): void {
    const at = this.saved.order.indexOf(key);
    const next = at < 0 ? undefined : this.entries.map((e) => e.frame.root).find((r) => this.saved.order.indexOf(r.dataset['key']!) > at);
    if (next) this.root.insertBefore(root, next);
    else this.root.append(root);
  }

  private applySize(e: Entry): void {
    const cols = Math.max(2, Math.min(GRID_COLS, Math.round(e.size.cols)));
    const rows = Math.max(2, Math.round(e.size.rows));
    e.size = { cols, rows };
    e.frame.root.style.setProperty('--cols', String(cols));
    e.frame.root.style.setProperty('--rows', String(rows));
  }

  private save(): void {
    const order = [...this.root.children].map((c) => (c as HTMLElement).dataset['key']).filter((k): k is string => !!k);
    const sizes: Record<string, PanelSize> = { ...this.saved.sizes };
    for (const e of this.entries) sizes[e.key] = e.size;
    this.saved = { order: [...order, ...this.saved.order.filter((k) => !order.includes(k))], sizes };
    try {
      localStorage.setItem(STORAGE_KEY, JSON.stringify(this.saved));
    } catch {
      // Storage full or denied: the layout just is not kept.
    }
  }

  private makeFrame(key: string, title: string): PanelFrame {
    const root = document.createElement('section');
    root.className = 'panel';
    root.dataset['testid'] = key;
    root.dataset['key'] = key;
    root.tabIndex = -1;
    const head = document.createElement('header');
    head.className = 'panel-head';
    const h2 = document.createElement('h2');
    h2.dataset['testid'] = `${key}-title`;
    h2.title = 'Drag to move, double-click to maximise';
    head.append(h2);
    const body = document.createElement('div');
    body.className = 'panel-body';
    const grip = document.createElement('div');
    grip.className = 'panel-grip';
    grip.dataset['testid'] = `${key}-resize`;
    grip.title = 'Drag to resize';
    root.append(head, body, grip);
    const frame: PanelFrame = {
      root,
      body,
      key,
      setTitle: (t) => {
        h2.textContent = t;
        root.setAttribute('aria-label', t);
      },
      addTool: (label, id, tip, onClick) => {
        const b = button(label, id, tip, onClick);
        b.setAttribute('aria-label', tip);
        head.append(b);
        return b;
      },
    };
    frame.setTitle(title);
    h2.addEventListener('dblclick', () => this.toggleMaximised(key));
    this.dragToMove(h2, root);
    this.dragToResize(grip, key);
    return frame;
  }

  private dragToMove(handle: HTMLElement, root: HTMLElement): void {
    handle.addEventListener('pointerdown', (down) => {
      if (down.button !== 0 || root.classList.contains('maximised')) return;
      handle.setPointerCapture(down.pointerId);
      root.classList.add('moving');
      const up = (e: PointerEvent) => {
        handle.removeEventListener('pointerup', up);
        root.classList.remove('moving');
        if (Math.hypot(e.clientX - down.clientX, e.clientY - down.clientY) < 8) return;
        const target = document.elementFromPoint(e.clientX, e.clientY)?.closest<HTMLElement>('.panel');
        if (!target || target === root || target.parentElement !== this.root) return;
        const box = target.getBoundingClientRect();
        const after = this.narrow() ? e.clientY > box.top + box.height / 2 : e.clientX > box.left + box.width / 2;
        target.insertAdjacentElement(after ? 'afterend' : 'beforebegin', root);
        this.save();
      };
      handle.addEventListener('pointerup', up);
    });
  }

  private dragToResize(grip: HTMLElement, key: string): void {
    grip.addEventListener('pointerdown', (down) => {
      const e = this.entries.find((x) => x.key === key);
      if (!e || down.button !== 0) return;
      down.preventDefault();
      grip.setPointerCapture(down.pointerId);
      const start = e.size;
      const cell = this.cellSize();
      const move = (m: PointerEvent) => {
        e.size = { cols: start.cols + (m.clientX - down.clientX) / cell.w, rows: start.rows + (m.clientY - down.clientY) / cell.h };
        this.applySize(e);
      };
      const up = () => {
        grip.removeEventListener('pointermove', move);
        grip.removeEventListener('pointerup', up);
        this.save();
      };
      grip.addEventListener('pointermove', move);
      grip.addEventListener('pointerup', up);
    });
  }

  private cellSize(): { w: number; h: number } {
    const style = getComputedStyle(this.root);
    const gap = parseFloat(style.columnGap) || 0;
    return { w: (this.root.clientWidth + gap) / GRID_COLS, h: (parseFloat(style.getPropertyValue('--row-unit')) || 40) + gap };
  }

  private narrow(): boolean {
    return matchMedia(NARROW).matches;
  }
}

function loadLayout(): SavedLayout {
  try {
    const v = JSON.parse(localStorage.getItem(STORAGE_KEY) ?? 'null') as SavedLayout | null;
    if (v && Array.isArray(v.order) && typeof v.sizes === 'object') return v;
  } catch {
    // A damaged entry: start from the default layout.
  }
  return { order: [], sizes: {} };
}
