/**
 * The side sheet of one instance: every variable its descriptor declares, with unit and live
 * value (numeric scalars are subscribed; the others are read with `get`), manipulatables
 * editable in place (`set`, or `seta` with "index value" for arrays, the reply shown), a plot
 * button for every numeric readable, and the instance's `help`.
 */
import type { ClassEntry, DiagramNode, VariableEntry } from '../../../worker/protocol.js';
import type { TelemetryStore } from '../telemetry-store.js';
import type { Studio } from './studio.js';
import { button } from '../dom.js';

const NUMERIC = new Set(['double', 'int', 'long', 'boolean']);
const REDRAW_MS = 100;

interface Row {
  readonly variable: VariableEntry;
  readonly value: HTMLElement;
  index: number;
}

/** The value in a `get`/`geta` reply (`… X.v == "1.5".`), or the reply itself. */
export function replyValue(text: string): string {
  return /== "([\s\S]*)"\.?$/.exec(text)?.[1] ?? text;
}

export class VariableSheet {
  readonly root = document.createElement('aside');
  private rows: Row[] = [];
  private instance: string | undefined;
  private nextDraw = 0;
  private epoch = -1;

  constructor(private readonly studio: Studio) {
    this.root.className = 'schematic-sheet';
    this.root.dataset['testid'] = 'schematic-sheet';
    this.root.hidden = true;
  }

  close(): void {
    this.root.hidden = true;
    this.instance = undefined;
    this.rows = [];
  }

  open(node: DiagramNode, cls: ClassEntry | undefined): void {
    this.instance = node.id;
    this.rows = [];
    this.epoch = -1;
    this.root.hidden = false;
    this.root.replaceChildren();
    const head = document.createElement('header');
    const title = document.createElement('h3');
    title.textContent = node.id;
    title.dataset['testid'] = 'schematic-sheet-title';
    const close = button('×', 'schematic-sheet-close', 'Close the sheet', () => this.close());
    head.append(title, close);
    const about = document.createElement('p');
    about.className = 'sheet-about';
    about.textContent = `${node.label}${cls?.summary ? ` — ${cls.summary}` : ''}`;
    const reply = document.createElement('pre');
    reply.className = 'sheet-reply';
    reply.dataset['testid'] = 'schematic-sheet-reply';
    const help = document.createElement('pre');
    help.className = 'sheet-help';
    help.dataset['testid'] = 'schematic-sheet-help';
    help.hidden = true;
    const live = this.studio.live;
    const tools = document.createElement('div');
    tools.className = 'sheet-tools';
    tools.append(
      button('Help', 'schematic-sheet-help-button', `help ${node.id}`, () => {
        void this.studio.command(`help ${node.id}`).then((r) => {
          help.textContent = r.text;
          help.hidden = false;
        });
      }),
    );
    if (!live) {
      const note = document.createElement('span');
      note.textContent = 'Apply the input to see live values.';
      tools.append(note);
    }
    const table = document.createElement('table');
    table.innerHTML = '<thead><tr><th>Variable</th><th>Value</th><th>Unit</th><th></th></tr></thead>';
    const tbody = document.createElement('tbody');
    table.append(tbody);
    for (const v of cls?.variables ?? []) {
      const tr = document.createElement('tr');
      tr.dataset['testid'] = `schematic-sheet-var-${v.name}`;
      const name = document.createElement('td');
      name.textContent = v.name;
      name.title = [v.description, v.access, v.type, v.xmlUnit ? `written in ${v.xmlUnit} in the input` : ''].filter(Boolean).join(' · ');
      const value = document.createElement('td');
      value.className = 'value';
      value.dataset['testid'] = `schematic-sheet-value-${v.name}`;
      const unit = document.createElement('td');
      unit.className = 'unit';
      unit.textContent = v.unit ?? '';
      const act = document.createElement('td');
      const scalar = NUMERIC.has(v.type);
      if (live && scalar) {
        act.append(
          button('plot', `schematic-sheet-plot-${v.name}`, `Plot ${node.id}.${v.name}`, () => {
            void this.studio.host.subscribe(node.id, v.name).then((c) => this.studio.host.plot([c.header]));
          }),
        );
      }
      tr.append(name, value, unit, act);
      tbody.append(tr);
      const row: Row = { variable: v, value, index: -1 };
      this.rows.push(row);
      if (!live) continue;
      if (scalar) this.studio.host.subscribe(node.id, v.name).catch(() => {});
      else void this.refresh(row);
      if (v.access === 'manipulatable') {
        const input = document.createElement('input');
        input.type = 'text';
        input.dataset['testid'] = `schematic-sheet-input-${v.name}`;
        input.setAttribute('aria-label', `New value of ${v.name}`);
        input.placeholder = v.type.endsWith('[]') ? 'index value' : 'new value';
        input.addEventListener('keydown', (e) => {
          if (e.key !== 'Enter' || input.value.trim() === '') return;
          const arg = input.value.trim();
          const indexed = /^(\d+)\s+(\S.*)$/.exec(arg);
          const line = v.type.endsWith('[]') && indexed ? `seta ${node.id} ${v.name} ${indexed[1]} ${indexed[2]}` : `set ${node.id} ${v.name} ${arg}`;
          void this.studio.command(line).then((r) => {
            reply.textContent = r.text;
            reply.classList.toggle('failed', !r.ok);
            if (r.ok) input.value = '';
            if (!scalar) void this.refresh(row);
          });
        });
        value.append(input);
      }
    }
    if (!cls) about.textContent += ' (class not in the model library: no variables known)';
    this.root.append(head, about, tools, reply, help, table);
  }

  private async refresh(row: Row): Promise<void> {
    const instance = this.instance;
    const r = await this.studio.command(`get ${instance} ${row.variable.name}`);
    if (instance !== this.instance) return;
    this.setValue(row, r.ok ? replyValue(r.text) : '—');
  }

  private setValue(row: Row, text: string): void {
    const input = row.value.querySelector('input');
    const span = row.value.querySelector('span') ?? document.createElement('span');
    span.textContent = text;
    if (!span.parentNode) row.value.prepend(span);
    if (input && document.activeElement !== input) input.title = text;
  }

  draw(store: TelemetryStore): void {
    if (!this.instance || this.rows.length === 0 || store.length === 0) return;
    const now = performance.now();
    if (now < this.nextDraw) return;
    this.nextDraw = now + REDRAW_MS;
    const refind = this.epoch !== store.epoch || this.rows.some((r) => r.index < 0 && NUMERIC.has(r.variable.type));
    this.epoch = store.epoch;
    for (const row of this.rows) {
      if (!NUMERIC.has(row.variable.type)) continue;
      if (refind) row.index = store.columns.findIndex((c) => c.model === this.instance && c.variable === row.variable.name);
      if (row.index >= 0) this.setValue(row, String(store.column(row.index)[store.length - 1]));
    }
  }
}
