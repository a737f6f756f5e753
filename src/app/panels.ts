/**
 * The workspace's panels (plots, ground track, 3D view). A panel owns its body element and
 * draws from the telemetry store when asked; the host gives it a titled frame, calls `draw`
 * once per animation frame and `resize` when its box changes. A new kind of panel touches no
 * other panel.
 */
import type { TelemetryStore } from './telemetry-store.js';

export interface Panel {
  /** Draws what changed since the last call (cheap when nothing did). */
  draw(store: TelemetryStore): void;
  resize(width: number, height: number): void;
  dispose(): void;
}

export interface PanelFrame {
  readonly root: HTMLElement;
  readonly body: HTMLElement;
  setTitle(title: string): void;
  /** Adds a title-bar button. */
  addTool(label: string, testId: string, title: string, onClick: () => void): HTMLButtonElement;
}

interface Entry {
  readonly key: string;
  readonly frame: PanelFrame;
  readonly panel: Panel;
  readonly observer: ResizeObserver;
}

export class PanelHost {
  private readonly entries: Entry[] = [];

  constructor(private readonly workspace: HTMLElement) {}

  /** The panel registered under this key, if open. */
  has(key: string): boolean {
    return this.entries.some((e) => e.key === key);
  }

  focus(key: string): void {
    this.entries.find((e) => e.key === key)?.frame.root.focus();
  }

  /** Opens a panel: `make` builds it inside the frame it is given. */
  open(key: string, testId: string, title: string, make: (frame: PanelFrame) => Panel): void {
    const root = document.createElement('section');
    root.className = 'panel';
    root.dataset['testid'] = testId;
    root.tabIndex = -1;
    const head = document.createElement('header');
    head.className = 'panel-head';
    const h2 = document.createElement('h2');
    head.append(h2);
    const body = document.createElement('div');
    body.className = 'panel-body';
    root.append(head, body);
    root.setAttribute('aria-label', title);
    const frame: PanelFrame = {
      root,
      body,
      setTitle: (t) => {
        h2.textContent = t;
        h2.title = t;
        root.setAttribute('aria-label', t);
      },
      addTool: (label, id, tip, onClick) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.textContent = label;
        b.title = tip;
        b.dataset['testid'] = id;
        b.setAttribute('aria-label', tip);
        b.addEventListener('click', onClick);
        head.append(b);
        return b;
      },
    };
    frame.setTitle(title);
    this.workspace.append(root);
    const panel = make(frame);
    frame.addTool('×', `${testId}-close`, `Close ${title}`, () => this.close(key));
    const observer = new ResizeObserver(() => panel.resize(body.clientWidth, body.clientHeight));
    observer.observe(body);
    this.entries.push({ key, frame, panel, observer });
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

  draw(store: TelemetryStore): void {
    for (const e of this.entries) e.panel.draw(store);
  }
}
