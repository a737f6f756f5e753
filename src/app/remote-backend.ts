/**
 * The remote simulator: `osk-sim INPUT OUT --serve` over a WebSocket (Java OSK's two-program
 * setup). Text frames are command lines out and replies in (one reply per line, in order);
 * binary frames are OSKPackets (worker/telemetry/packet.ts) carrying the column layout and one
 * row per step (frames.ts). This adapter turns them into the same protocol messages the in-page
 * worker sends. What the wire does not carry is said plainly: the server has no status frames,
 * so the run state is inferred from the replies and the telemetry, and loading, subscriptions
 * and the table download are the server's own business (its table file is on its disk).
 */
import type { RunnerStatus } from '../../worker/control/run-control-types.js';
import type { SimState } from '../../worker/kernel/simulation-types.js';
import { decodePacket } from '../../worker/telemetry/packet.js';
import { TelemetryDecoder } from '../../worker/telemetry/frames.js';
import type { SimToUi, UiToSim } from '../../worker/protocol.js';
import type { SimBackend } from './backend.js';

const BATCH_MS = 16;
/** Command word → the state a successful reply leaves the simulator in. */
const STATE_AFTER: Record<string, SimState> = { RUN: 'RUNNING', RESUME: 'RUNNING', STOP: 'PAUSED', PAUSE: 'PAUSED', SHUTDOWN: 'FINISHED' };

export class RemoteBackend implements SimBackend {
  readonly label = 'remote osk-sim --serve';
  readonly canLoad = false;
  private readonly ws: WebSocket;
  private readonly decoder = new TelemetryDecoder();
  private listener: (msg: SimToUi) => void = () => {};
  private readonly pending: { id: number; word: string }[] = [];
  private layoutVersion = -1;
  private width = 0;
  private rows: { step: number; timeMs: number; values: Float64Array }[] = [];
  private timer: ReturnType<typeof setTimeout> | undefined;
  private status: RunnerStatus = { state: 'NOT_RUNNING', steps: 0, timeMs: 0, realTimeFactor: 0, pacing: 'realtime' };
  private rate = { wall: 0, sim: 0 };

  constructor(private readonly url: string) {
    this.ws = new WebSocket(url);
    this.ws.binaryType = 'arraybuffer';
    this.ws.onopen = () => this.listener({ type: 'log', level: 'info', text: `Connected to ${url}` });
    this.ws.onerror = () => this.listener({ type: 'log', level: 'error', text: `Cannot reach the simulator at ${url} (is osk-sim --serve running, and is this page's origin allowed?)` });
    this.ws.onclose = (e) => {
      this.listener({ type: 'log', level: 'warn', text: `Connection to ${url} closed (${e.code}${e.reason ? `: ${e.reason}` : ''})` });
      this.setStatus({ state: 'FINISHED' });
    };
    this.ws.onmessage = (e: MessageEvent<ArrayBuffer | string>) => (typeof e.data === 'string' ? this.reply(e.data) : this.packet(new Uint8Array(e.data)));
  }

  onMessage(listener: (msg: SimToUi) => void): void {
    this.listener = listener;
  }

  send(msg: UiToSim): void {
    switch (msg.type) {
      case 'command':
        if (this.ws.readyState !== WebSocket.OPEN) {
          this.listener({ type: 'reply', id: msg.id, text: `Not connected to ${this.url}.`, ok: false });
          return;
        }
        this.pending.push({ id: msg.id, word: msg.line.trim().split(/\s+/)[0]!.toUpperCase() });
        this.ws.send(msg.line);
        return;
      case 'subscribe':
        this.listener({ type: 'subscribe-error', instance: msg.instance, variable: msg.variable, message: 'a remote simulator sends only its logged columns' });
        return;
      default:
        this.listener({ type: 'log', level: 'warn', text: `The remote simulator does not support "${msg.type}" (its pacing is set by --fast, its table is written to its own output file).` });
    }
  }

  close(): void {
    this.ws.onclose = null;
    this.ws.close();
    clearTimeout(this.timer);
  }

  private reply(text: string): void {
    const cmd = this.pending.shift();
    const ok = /^\[[A-Z]+\] Command successful/.test(text);
    this.listener({ type: 'reply', id: cmd?.id ?? 0, text, ok });
    const next = cmd && ok ? STATE_AFTER[cmd.word] : undefined;
    if (next) this.setStatus({ state: next });
  }

  private packet(raw: Uint8Array): void {
    const r = decodePacket(raw);
    if (!r.ok) {
      this.listener({ type: 'log', level: 'warn', text: `Dropped a telemetry packet: ${r.message}` });
      return;
    }
    const ev = this.decoder.accept(r.packet);
    if (!ev) return;
    if (ev.kind === 'layout') {
      this.flush();
      this.layoutVersion = ev.version;
      this.width = ev.columns.length;
      this.listener({ type: 'loaded', file: this.url, columns: ev.columns, instances: [], intervalMs: 0 });
      return;
    }
    if (ev.version !== this.layoutVersion || ev.frame.values.length !== this.width) return;
    this.rows.push({ step: ev.frame.step, timeMs: ev.frame.timeMs, values: ev.frame.values });
    this.timer ??= setTimeout(() => this.flush(), BATCH_MS);
  }

  /** One telemetry message per ~16 ms, like the worker's batches. */
  private flush(): void {
    clearTimeout(this.timer);
    this.timer = undefined;
    const n = this.rows.length;
    if (n === 0) return;
    const values = new Float64Array(n * this.width);
    this.rows.forEach((r, i) => values.set(r.values, i * this.width));
    const last = this.rows[n - 1]!;
    this.listener({
      type: 'telemetry',
      rows: n,
      width: this.width,
      steps: Float64Array.from(this.rows, (r) => r.step),
      times: Float64Array.from(this.rows, (r) => r.timeMs),
      values,
    });
    this.rows = [];
    const now = performance.now();
    const dt = now - this.rate.wall;
    const factor = dt >= 1000 ? (last.timeMs - this.rate.sim) / dt : this.status.realTimeFactor;
    if (dt >= 1000) this.rate = { wall: now, sim: last.timeMs };
    const state = this.status.state === 'FINISHED' || this.status.state === 'PAUSED' ? this.status.state : 'RUNNING';
    this.setStatus({ state, steps: last.step, timeMs: last.timeMs, realTimeFactor: factor });
  }

  private setStatus(change: Partial<RunnerStatus>): void {
    this.status = { ...this.status, ...change };
    this.listener({ type: 'status', status: this.status });
  }
}
