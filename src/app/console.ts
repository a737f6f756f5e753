/**
 * The Cmd Window and the Log Window of OSK's MMI. The Cmd Window sends a line on Enter, recalls
 * earlier lines with Up/Down and shows each reply exactly as the command engine wrote it. The
 * Log Window lists the simulator's messages and run-state changes, and — where OSK's showed the
 * decoded packets — the latest value of every logged parameter with its unit.
 */
import type { LogLevel } from '../../worker/kernel/log.js';
import { isoStamp } from './download.js';
import type { TelemetryStore } from './telemetry-store.js';

/** Messages kept on screen; the download keeps all of them. */
const SHOWN_MESSAGES = 1000;
const VALUES_EVERY_MS = 100;

export class CmdWindow {
  private readonly history: string[] = [];
  private recall = 0;
  private nextId = 1;
  private readonly pending = new Map<number, HTMLElement>();

  constructor(
    private readonly output: HTMLElement,
    private readonly input: HTMLInputElement,
    private readonly send: (line: string, id: number) => void,
  ) {
    input.addEventListener('keydown', (e) => this.key(e));
  }

  /** Sends a line as if typed (the File menu's items do this). */
  submit(line: string): void {
    const id = this.nextId++;
    const entry = document.createElement('div');
    const sent = document.createElement('div');
    sent.className = 'sent';
    sent.textContent = `> ${line}`;
    entry.append(sent);
    this.output.append(entry);
    this.pending.set(id, entry);
    this.scroll();
    this.send(line, id);
  }

  reply(id: number, text: string, ok: boolean): void {
    const r = document.createElement('div');
    r.className = ok ? 'reply' : 'reply failed';
    r.dataset['testid'] = 'cmd-reply';
    r.textContent = text;
    const entry = this.pending.get(id);
    this.pending.delete(id);
    (entry ?? this.output).append(r);
    this.scroll();
  }

  private key(e: KeyboardEvent): void {
    if (e.key === 'Enter') {
      const line = this.input.value.trim();
      if (line === '') return;
      if (this.history[this.history.length - 1] !== line) this.history.push(line);
      this.recall = this.history.length;
      this.input.value = '';
      this.submit(line);
    } else if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
      e.preventDefault();
      this.recall = Math.max(0, Math.min(this.history.length, this.recall + (e.key === 'ArrowUp' ? -1 : 1)));
      this.input.value = this.history[this.recall] ?? '';
      this.input.setSelectionRange(this.input.value.length, this.input.value.length);
    }
  }

  private scroll(): void {
    this.output.scrollTop = this.output.scrollHeight;
  }
}

interface LogLine {
  readonly wallMs: number;
  readonly level: LogLevel | 'state';
  readonly text: string;
  readonly source?: string;
}

export class LogWindow {
  private readonly lines: LogLine[] = [];
  private valuesAt = 0;
  private valuesVersion = -1;
  private valueCells: HTMLTableCellElement[] = [];
  private valuesEpoch = -1;
  private valuesWidth = -1;

  constructor(
    private readonly messages: HTMLElement,
    private readonly values: HTMLTableElement,
  ) {}

  add(level: LogLevel | 'state', text: string, source?: string): void {
    const line: LogLine = source === undefined ? { wallMs: Date.now(), level, text } : { wallMs: Date.now(), level, text, source };
    this.lines.push(line);
    const div = document.createElement('div');
    div.className = level;
    div.textContent = `${source ? `[${source}] ` : ''}${text}`;
    this.messages.append(div);
    while (this.messages.childElementCount > SHOWN_MESSAGES) this.messages.firstElementChild!.remove();
    this.messages.scrollTop = this.messages.scrollHeight;
  }

  /** The whole log as text: wall-clock time, level, source, message. */
  text(): string {
    return this.lines.map((l) => `${isoStamp(l.wallMs)} ${l.level.toUpperCase().padEnd(5)} ${l.source ? `[${l.source}] ` : ''}${l.text}\n`).join('');
  }

  /** Refreshes the latest-values table, at most every 100 ms (readable, and cheap). */
  drawValues(store: TelemetryStore): void {
    const now = performance.now();
    if (store.version === this.valuesVersion || now - this.valuesAt < VALUES_EVERY_MS) return;
    this.valuesAt = now;
    this.valuesVersion = store.version;
    if (store.epoch !== this.valuesEpoch || store.columns.length !== this.valuesWidth) this.buildRows(store);
    const i = store.length - 1;
    this.valueCells.forEach((cell, c) => (cell.textContent = i < 0 ? '—' : formatValue(store.column(c)[i]!, store.columns[c]!.variable)));
  }

  private buildRows(store: TelemetryStore): void {
    this.valuesEpoch = store.epoch;
    this.valuesWidth = store.columns.length;
    const body = this.values.tBodies[0]!;
    body.replaceChildren();
    this.valueCells = store.columns.map((c) => {
      const tr = body.insertRow();
      tr.insertCell().textContent = c.header;
      const v = tr.insertCell();
      tr.insertCell().textContent = c.variable === 'simulatedMissionTime' ? 'UTC' : (c.unit ?? '');
      return v;
    });
  }
}

function formatValue(v: number, variable: string): string {
  if (!Number.isFinite(v)) return String(v);
  if (variable === 'simulatedMissionTime') return isoStamp(v);
  const a = Math.abs(v);
  return a !== 0 && (a >= 1e9 || a < 1e-4) ? v.toExponential(6) : v.toFixed(6);
}
