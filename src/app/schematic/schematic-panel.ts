/**
 * Figures → Schematic: the loaded (or edited) system as a flow diagram, laid out by the tools
 * worker. Lines are coloured live by a chosen quantity of their port (subscribed when not
 * logged), symbols carry their live values, a click opens the instance's variable sheet.
 * Building by hand: the palette adds a component, dragging from a port to a free port of the
 * same type connects them (to empty space: an open end), Delete removes the selection. Every
 * such edit is an edit of the input text, which the editor shows and the diagram is redrawn from.
 */
import type { Catalogue, ClassEntry, DiagramEdge, DiagramNode, DiagramPort, LaidOutDiagram, LineKind, Point, Quantity } from '../../../worker/protocol.js';
import { liveQuantities } from '../../../worker/protocol.js';
import type { FrameSample, Panel, PanelFrame } from '../panels.js';
import { download } from '../download.js';
import type { Studio } from './studio.js';
import { drawSymbol, LABEL_SPACE, svg } from './symbols.js';
import { VariableSheet } from './variable-sheet.js';
import { formatValue } from './format.js';
import { button } from '../dom.js';
import schematicCss from './schematic.css?raw';
import './panel.css';

const QUANTITIES: readonly { readonly id: Quantity; readonly label: string; readonly unit: string }[] = [
  { id: 'pressure', label: 'Pressure', unit: 'Pa' },
  { id: 'temperature', label: 'Temperature', unit: 'K' },
  { id: 'massflow', label: 'Mass flow', unit: 'kg/s' },
];

/** The colour scale, low to high: blue, cyan, green, yellow, red. */
const SCALE: readonly (readonly [number, number, number])[] = [
  [59, 130, 246],
  [34, 211, 238],
  [132, 204, 22],
  [250, 204, 21],
  [239, 68, 68],
];

export function scaleColour(t: number): string {
  const x = Math.min(Math.max(t, 0), 1) * (SCALE.length - 1);
  const i = Math.min(Math.floor(x), SCALE.length - 2);
  const f = x - i;
  const [a, b] = [SCALE[i]!, SCALE[i + 1]!];
  return `rgb(${a.map((v, k) => Math.round(v + (b[k]! - v) * f)).join(',')})`;
}

const PORT_TYPE: Readonly<Record<LineKind, 'PureGasPort' | 'PureLiquidPort' | 'AnalogPort' | undefined>> = {
  gas: 'PureGasPort',
  liquid: 'PureLiquidPort',
  analog: 'AnalogPort',
  other: undefined,
};

/** Boundary values of an open end: a small vent downstream, a source at 10 bar upstream. */
const OPEN_END_VARIABLES: Readonly<Record<'in' | 'out', readonly string[]>> = {
  out: [
    '<variable name="boundaryFluid">Helium</variable>',
    '<variable name="boundaryPressure">-999999.99</variable>',
    '<variable name="boundaryTemperature">-999999.99</variable>',
    '<variable name="boundaryMassflow" unit="kg/s">0.01</variable>',
  ],
  in: [
    '<variable name="fluid">Helium</variable>',
    '<variable name="pressure" unit="Pa">1000000.0</variable>',
    '<variable name="temperature" unit="K">300.0</variable>',
    '<variable name="massflow" unit="kg/s">0.0</variable>',
  ],
};

interface LiveBinding {
  readonly model: string;
  readonly variable: string;
  /** Column in the store, once subscribed (−1 before). */
  index: number;
  readonly apply: (value: number) => void;
}

/** The port instance that carries a connection's values: its `from` end, or its `to` end at an open start. */
const portInstance = (e: DiagramEdge): string => (e.source.node.startsWith('open:') ? `${e.target.node}.${e.target.port}` : `${e.source.node}.${e.source.port}`);

export class SchematicPanel implements Panel {
  private readonly svgEl: SVGSVGElement;
  private readonly viewport: SVGGElement;
  private readonly legend: HTMLElement;
  private readonly status: HTMLElement;
  private readonly sheet: VariableSheet;
  private readonly quantitySelect: HTMLSelectElement;
  private diagram: LaidOutDiagram | undefined;
  private view = { x: 0, y: 0, k: 1 };
  private fitted = false;
  private width = 400;
  private height = 300;
  private bindings: LiveBinding[] = [];
  private boundEpoch = -1;
  private drawnVersion = -1;
  private range: [number, number] = [Infinity, -Infinity];
  private selected: { kind: 'node' | 'edge'; id: string } | undefined;
  private catalogue: Catalogue | undefined;
  private readonly unsubscribe: (() => void)[] = [];

  constructor(
    frame: PanelFrame,
    private readonly studio: Studio,
  ) {
    const body = frame.body;
    body.classList.add('schematic-body');
    const bar = document.createElement('div');
    bar.className = 'schematic-bar';
    this.quantitySelect = document.createElement('select');
    this.quantitySelect.dataset['testid'] = 'schematic-quantity';
    this.quantitySelect.setAttribute('aria-label', 'Colour lines by');
    for (const q of QUANTITIES) this.quantitySelect.append(new Option(`Colour: ${q.label.toLowerCase()}`, q.id));
    this.quantitySelect.addEventListener('change', () => this.bindLive(true));
    const palette = document.createElement('select');
    palette.dataset['testid'] = 'schematic-palette';
    palette.setAttribute('aria-label', 'Add a component');
    palette.append(new Option('Add component…', ''));
    palette.addEventListener('change', () => {
      const cls = palette.value;
      palette.value = '';
      if (cls) void this.studio.addComponent(cls).then((name) => (this.selected = { kind: 'node', id: name }));
    });
    void studio.catalogue().then(({ catalogue }) => {
      this.catalogue = catalogue;
      for (const c of catalogue.classes) palette.append(new Option(c.name, c.className));
    });
    this.status = document.createElement('span');
    this.status.className = 'schematic-status';
    this.status.dataset['testid'] = 'schematic-status';
    bar.append(
      this.quantitySelect,
      palette,
      button('Delete', 'schematic-delete', 'Delete the selected component or line (Delete key)', () => this.deleteSelected()),
      button('New system', 'schematic-new', 'Start an empty system to build from the palette', () => this.studio.newSystem()),
      button('Fit', 'schematic-fit', 'Fit the whole system into view', () => this.fit()),
      button('SVG', 'schematic-export', 'Download the schematic as SVG', () => this.exportSvg()),
      this.status,
    );
    const stage = document.createElement('div');
    stage.className = 'schematic-stage';
    this.svgEl = svg('svg', { 'data-testid': 'schematic-svg', role: 'img', 'aria-label': 'System schematic', tabindex: 0 });
    svg('style', {}, this.svgEl).textContent = schematicCss;
    this.viewport = svg('g', { class: 'viewport' }, this.svgEl);
    this.legend = document.createElement('div');
    this.legend.className = 'schematic-legend';
    this.legend.dataset['testid'] = 'schematic-legend';
    this.sheet = new VariableSheet(studio);
    stage.append(this.svgEl, this.legend, this.sheet.root);
    body.append(bar, stage);
    this.wirePanZoom();
    this.wireConnecting();
    this.svgEl.addEventListener('keydown', (e) => {
      if (e.key === 'Delete' || e.key === 'Backspace') this.deleteSelected();
    });
    this.unsubscribe.push(
      studio.onAnalysis((a) => {
        if (a.diagram && a.diagram !== this.diagram) this.render(a.diagram);
        this.showStatus();
      }),
      studio.onLoaded(() => this.bindLive(true)),
      studio.onText(() => this.showStatus()),
    );
    if (studio.analysis?.diagram) this.render(studio.analysis.diagram);
    this.showStatus();
  }

  private showStatus(): void {
    const a = this.studio.analysis;
    const n = this.diagram?.nodes.filter((x) => x.symbol !== 'open-end').length ?? 0;
    const lines = this.diagram?.edges.filter((e) => e.kind !== 'signal').length ?? 0;
    const problem = a?.diagnostics[0]?.message;
    this.status.textContent = `${n} models, ${lines} connections${this.studio.live ? ' · live' : this.studio.dirty ? ' · edited, not applied' : ''}${problem ? ` · ${problem}` : ''}`;
    this.status.classList.toggle('failed', problem !== undefined);
  }

  // ---- drawing ---------------------------------------------------------------------------

  private render(d: LaidOutDiagram): void {
    this.diagram = d;
    this.viewport.replaceChildren();
    const { layout } = d;
    const groups = svg('g', { class: 'groups' }, this.viewport);
    for (const g of d.groups) {
      const b = layout.groups[g.id];
      if (!b) continue;
      const el = svg('g', { class: 'group', 'data-testid': `schematic-group-${g.id}` }, groups);
      svg('rect', { x: b.x, y: b.y, width: b.width, height: b.height, rx: 6 }, el);
      svg('text', { x: b.x + 8, y: b.y + 15, class: 'group-label' }, el).textContent = `${g.id} (${g.level})`;
    }
    const edges = svg('g', { class: 'edges' }, this.viewport);
    for (const e of d.edges) {
      const points = layout.edges[e.id];
      if (!points || points.length < 2) continue;
      const el = svg('g', { class: `edge ${e.kind}`, 'data-testid': `schematic-edge-${e.id}`, 'data-kind': e.kind, 'data-id': e.id }, edges);
      const path = pathOf(points);
      svg('path', { d: path, class: 'hit' }, el);
      svg('path', { d: path, class: 'stroke' }, el);
      if (e.kind === 'gas') svg('path', { d: path, class: 'core' }, el);
      svg('title', {}, el).textContent = `${e.id} (${e.label})`;
    }
    const nodes = svg('g', { class: 'nodes' }, this.viewport);
    for (const n of d.nodes) {
      const b = layout.nodes[n.id];
      if (b) this.drawNode(nodes, n, b);
    }
    this.fitted ||= this.fit();
    this.applyView();
    this.markSelection();
    this.bindLive(false);
  }

  private drawNode(parent: SVGGElement, n: DiagramNode, b: { x: number; y: number; width: number; height: number }): void {
    const g = svg('g', { class: `node ${n.symbol}${n.known ? '' : ' unknown'}`, 'data-testid': `schematic-node-${n.id}`, 'data-class': n.label, 'data-id': n.id, transform: `translate(${b.x},${b.y})` }, parent);
    svg('rect', { class: 'frame', width: b.width, height: b.height, rx: 4 }, g);
    drawSymbol(g, n.symbol, b.width, b.height, n.label);
    if (n.symbol !== 'open-end') {
      svg('text', { x: b.width / 2, y: b.height - LABEL_SPACE + 11, class: 'name' }, g).textContent = n.id;
      svg('text', { x: b.width / 2, y: b.height - LABEL_SPACE + 22, class: 'badge' }, g);
    }
    svg('title', {}, g).textContent = `${n.id}: ${n.className || n.label}`;
    for (const p of n.ports) {
      const at = this.diagram!.layout.ports[p.id];
      if (!at) continue;
      const c = svg('circle', { class: `port ${p.kind}${p.declared ? '' : ' undeclared'}`, cx: at.x - b.x, cy: at.y - b.y, r: 4.5, 'data-testid': `schematic-port-${p.id}`, 'data-port': p.id }, g);
      svg('title', {}, c).textContent = `${p.name} (${PORT_TYPE[p.kind] ?? 'unknown port class'}, ${p.direction})`;
    }
  }

  private applyView(): void {
    this.viewport.setAttribute('transform', `translate(${this.view.x},${this.view.y}) scale(${this.view.k})`);
  }

  /** Fits the diagram into the panel; false while there is nothing to fit. */
  private fit(): boolean {
    const l = this.diagram?.layout;
    if (!l || l.width === 0 || this.width < 10) return false;
    const k = Math.min(this.width / l.width, this.height / l.height) * 0.98;
    this.view = { k, x: (this.width - l.width * k) / 2, y: (this.height - l.height * k) / 2 };
    this.applyView();
    return true;
  }

  private wirePanZoom(): void {
    this.svgEl.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        const r = this.svgEl.getBoundingClientRect();
        const f = Math.exp(-e.deltaY * 0.0015);
        const [mx, my] = [e.clientX - r.left, e.clientY - r.top];
        this.view = { k: this.view.k * f, x: mx - (mx - this.view.x) * f, y: my - (my - this.view.y) * f };
        this.applyView();
      },
      { passive: false },
    );
    let pan: { x: number; y: number; vx: number; vy: number; moved: boolean } | undefined;
    this.svgEl.addEventListener('pointerdown', (e) => {
      if ((e.target as Element).closest('.port')) return;
      pan = { x: e.clientX, y: e.clientY, vx: this.view.x, vy: this.view.y, moved: false };
    });
    this.svgEl.addEventListener('pointermove', (e) => {
      if (!pan) return;
      const [dx, dy] = [e.clientX - pan.x, e.clientY - pan.y];
      if (Math.abs(dx) + Math.abs(dy) > 3) pan.moved = true;
      if (!pan.moved) return;
      this.view = { ...this.view, x: pan.vx + dx, y: pan.vy + dy };
      this.applyView();
    });
    this.svgEl.addEventListener('pointerup', (e) => {
      const moved = pan?.moved ?? true;
      pan = undefined;
      if (!moved) this.click(e.target as Element);
    });
  }

  private click(target: Element): void {
    this.svgEl.focus();
    const node = target.closest<SVGGElement>('.node');
    const edge = target.closest<SVGGElement>('.edge');
    if (node && !node.classList.contains('open-end')) {
      this.selected = { kind: 'node', id: node.dataset['id']! };
      const n = this.diagram!.nodes.find((x) => x.id === this.selected!.id)!;
      void this.studio.catalogue().then(({ catalogue }) => this.sheet.open(n, catalogue.classes.find((c) => c.className === n.className)));
    } else if (edge) {
      this.selected = { kind: 'edge', id: edge.dataset['id']! };
    } else {
      this.selected = undefined;
      this.sheet.close();
    }
    this.markSelection();
  }

  private markSelection(): void {
    for (const el of this.viewport.querySelectorAll('.selected')) el.classList.remove('selected');
    if (!this.selected) return;
    const sel = this.selected.kind === 'node' ? '.node' : '.edge';
    for (const el of this.viewport.querySelectorAll<SVGGElement>(sel)) if (el.dataset['id'] === this.selected.id) el.classList.add('selected');
  }

  private deleteSelected(): void {
    const s = this.selected;
    if (!s) return;
    this.selected = undefined;
    this.sheet.close();
    if (s.kind === 'node') {
      if (s.id.startsWith('open:')) this.studio.removeLine(s.id.slice('open:'.length));
      else this.studio.removeComponent(s.id);
      return;
    }
    const edge = this.diagram?.edges.find((e) => e.id === s.id);
    if (edge && edge.kind !== 'signal') this.studio.removeLine(s.id);
  }

  // ---- connecting by drag ------------------------------------------------------------------

  private portOf(id: string): { node: DiagramNode; port: DiagramPort } | undefined {
    for (const node of this.diagram?.nodes ?? []) {
      const port = node.ports.find((p) => p.id === id);
      if (port) return { node, port };
    }
    return undefined;
  }

  private connected(portId: string): boolean {
    return (this.diagram?.edges ?? []).some((e) => e.kind !== 'signal' && (`${e.source.node}.${e.source.port}` === portId || `${e.target.node}.${e.target.port}` === portId));
  }

  /** Whether a line may join these two ports: same type, one outlet and one inlet, both free, two models. */
  private accepts(a: { node: DiagramNode; port: DiagramPort }, b: { node: DiagramNode; port: DiagramPort }): boolean {
    return (
      a.node.id !== b.node.id &&
      a.port.kind === b.port.kind &&
      PORT_TYPE[a.port.kind] !== undefined &&
      a.port.direction !== b.port.direction &&
      !a.node.id.startsWith('open:') &&
      !b.node.id.startsWith('open:') &&
      !this.connected(a.port.id) &&
      !this.connected(b.port.id)
    );
  }

  private wireConnecting(): void {
    let drag: { from: { node: DiagramNode; port: DiagramPort }; start: Point; line: SVGPathElement } | undefined;
    const toDiagram = (e: PointerEvent): Point => {
      const r = this.svgEl.getBoundingClientRect();
      return { x: (e.clientX - r.left - this.view.x) / this.view.k, y: (e.clientY - r.top - this.view.y) / this.view.k };
    };
    this.svgEl.addEventListener('pointerdown', (e) => {
      const el = (e.target as Element).closest<SVGCircleElement>('.port');
      const from = el && this.portOf(el.dataset['port']!);
      if (!from || this.connected(from.port.id) || !PORT_TYPE[from.port.kind]) return;
      e.preventDefault();
      const start = this.diagram!.layout.ports[from.port.id]!;
      drag = { from, start, line: svg('path', { class: `rubber ${from.port.kind}`, d: `M${start.x},${start.y}` }, this.viewport) };
      for (const p of this.viewport.querySelectorAll<SVGCircleElement>('.port')) {
        const other = this.portOf(p.dataset['port']!);
        p.classList.toggle('accept', other !== undefined && this.accepts(from, other));
      }
    });
    window.addEventListener('pointermove', (e) => {
      if (!drag) return;
      const p = toDiagram(e);
      drag.line.setAttribute('d', `M${drag.start.x},${drag.start.y} L${p.x},${p.y}`);
    });
    window.addEventListener('pointerup', (e) => {
      if (!drag) return;
      const { from, line } = drag;
      drag = undefined;
      line.remove();
      for (const p of this.viewport.querySelectorAll('.accept')) p.classList.remove('accept');
      const hit = document.elementFromPoint(e.clientX, e.clientY)?.closest<SVGCircleElement>('.port');
      const to = hit && this.portOf(hit.dataset['port']!);
      const portClass = this.catalogue?.portClasses[PORT_TYPE[from.port.kind]!];
      if (!portClass) return;
      const ref = (x: { node: DiagramNode; port: DiagramPort }) => ({ model: x.node.id, port: x.port.name });
      if (to) {
        if (!this.accepts(from, to)) return;
        const [out, inp] = from.port.direction === 'out' ? [from, to] : [to, from];
        this.studio.connect(ref(out), ref(inp), portClass);
      } else if (this.svgEl.contains(document.elementFromPoint(e.clientX, e.clientY)) && from.port.kind !== 'analog') {
        // Dropped on empty space: an open end (OSK's model="null").
        const open = { model: 'null', port: 'open' };
        const dir = from.port.direction;
        this.studio.connect(dir === 'out' ? ref(from) : open, dir === 'out' ? open : ref(from), portClass, OPEN_END_VARIABLES[dir]);
      }
    });
  }

  // ---- live values -----------------------------------------------------------------------

  private get quantity(): Quantity {
    return this.quantitySelect.value as Quantity;
  }

  /** Subscribes what the picture shows: the chosen quantity of every fluid line, every badge. */
  private bindLive(newQuantity: boolean): void {
    this.bindings = [];
    this.drawnVersion = -1;
    this.boundEpoch = -1;
    if (newQuantity) this.range = [Infinity, -Infinity];
    for (const el of this.viewport.querySelectorAll<SVGGElement>('.edge')) el.style.removeProperty('--live');
    const d = this.diagram;
    if (!d || !this.studio.live) return this.drawLegend();
    const q = this.quantity;
    for (const e of d.edges) {
      if (e.kind !== 'gas' && e.kind !== 'liquid') continue;
      const el = this.viewport.querySelector<SVGGElement>(`.edge[data-id="${CSS.escape(e.id)}"]`);
      const title = el?.querySelector('title');
      this.bind(portInstance(e), q, (v) => {
        if (!el) return;
        const [lo, hi] = this.range;
        el.style.setProperty('--live', scaleColour(hi > lo ? (v - lo) / (hi - lo) : 0.5));
        if (title) title.textContent = `${e.id} (${e.label}): ${formatValue(v, QUANTITIES.find((x) => x.id === q)!.unit)}`;
      });
    }
    for (const n of d.nodes) {
      const badges = liveQuantities(n.label).badges;
      const text = this.viewport.querySelector<SVGGElement>(`.node[data-id="${CSS.escape(n.id)}"]`)?.querySelector<SVGTextElement>('.badge');
      if (!text || badges.length === 0) continue;
      const values = badges.map(() => NaN);
      badges.forEach((b, i) =>
        this.bind(n.id, b.variable, (v) => {
          values[i] = v;
          const cls = this.catalogue?.classes.find((c) => c.className === n.className);
          text.textContent = badges.map((x, k) => `${x.label} ${formatValue(values[k]!, unitOf(cls, x.variable), x.variable)}`).join(' · ');
        }),
      );
    }
    this.drawLegend();
  }

  private bind(model: string, variable: string, apply: (v: number) => void): void {
    const b: LiveBinding = { model, variable, index: -1, apply };
    this.bindings.push(b);
    this.studio.host.subscribe(model, variable).catch(() => {});
  }

  private drawLegend(): void {
    const q = QUANTITIES.find((x) => x.id === this.quantity)!;
    const [lo, hi] = this.range;
    const stops = SCALE.map((_, i) => scaleColour(i / (SCALE.length - 1))).join(',');
    const live = this.studio.live && hi >= lo;
    this.legend.innerHTML = '';
    const title = document.createElement('div');
    title.textContent = live ? `${q.label} of the lines` : 'Lines (not running: no live values)';
    const bar = document.createElement('div');
    bar.className = 'legend-bar';
    bar.style.background = `linear-gradient(to right, ${stops})`;
    bar.hidden = !live;
    const ends = document.createElement('div');
    ends.className = 'legend-ends';
    ends.dataset['testid'] = 'schematic-legend-range';
    ends.hidden = !live;
    ends.innerHTML = `<span>${live ? formatValue(lo, q.unit) : ''}</span><span>${live ? formatValue(hi, q.unit) : ''}</span>`;
    const key = document.createElement('div');
    key.className = 'legend-key';
    key.innerHTML = '<span class="k gas"></span>gas <span class="k liquid"></span>liquid <span class="k analog"></span>control <span class="k signal"></span>provider/subscriber';
    this.legend.append(title, bar, ends, key);
  }

  draw({ store }: FrameSample): void {
    this.sheet.draw(store);
    if (this.bindings.length === 0 || store.version === this.drawnVersion || store.length === 0) return;
    this.drawnVersion = store.version;
    if (this.boundEpoch !== store.epoch || this.bindings.some((b) => b.index < 0)) {
      this.boundEpoch = store.epoch;
      for (const b of this.bindings) b.index = store.columns.findIndex((c) => c.model === b.model && c.variable === b.variable);
    }
    const last = store.length - 1;
    const [lo0, hi0] = this.range;
    const q = this.quantity;
    for (const b of this.bindings) {
      if (b.index < 0 || b.variable !== q) continue;
      const v = store.column(b.index)[last]!;
      if (Number.isFinite(v)) this.range = [Math.min(this.range[0], v), Math.max(this.range[1], v)];
    }
    for (const b of this.bindings) {
      if (b.index < 0) continue;
      const v = store.column(b.index)[last]!;
      if (Number.isFinite(v)) b.apply(v);
    }
    if (this.range[0] !== lo0 || this.range[1] !== hi0) this.drawLegend();
  }

  resize(width: number, height: number): void {
    this.width = width;
    this.height = Math.max(0, height - 30);
    this.fitted ||= this.fit();
  }

  private exportSvg(): void {
    const copy = this.svgEl.cloneNode(true) as SVGSVGElement;
    const l = this.diagram?.layout;
    copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
    if (l) {
      copy.setAttribute('viewBox', `0 0 ${l.width} ${l.height}`);
      copy.setAttribute('width', String(l.width));
      copy.setAttribute('height', String(l.height));
      copy.querySelector('.viewport')!.removeAttribute('transform');
    }
    const text = new XMLSerializer().serializeToString(copy);
    const base = (this.studio.file.slice(this.studio.file.lastIndexOf('/') + 1) || 'system').replace(/\.xml$/i, '');
    download(new Blob([text], { type: 'image/svg+xml' }), `${base}-schematic.svg`);
  }

  dispose(): void {
    for (const u of this.unsubscribe) u();
    this.sheet.close();
  }
}

function unitOf(cls: ClassEntry | undefined, variable: string): string | undefined {
  return cls?.variables.find((v) => v.name === variable)?.unit;
}

function pathOf(points: readonly Point[]): string {
  return points.map((p, i) => `${i === 0 ? 'M' : 'L'}${p.x.toFixed(1)},${p.y.toFixed(1)}`).join(' ');
}
