/** A WebSocket test client of the simulator server: commands, decoded telemetry, close codes. */
import { WebSocket } from 'ws';
import { decodePacket, type OskPacket } from '../../worker/telemetry/packet.js';
import { TelemetryDecoder, type TelemetryEvent } from '../../worker/telemetry/frames.js';

export class SimClient {
  readonly ws: WebSocket;
  readonly packets: OskPacket[] = [];
  readonly events: TelemetryEvent[] = [];
  readonly invalid: string[] = [];
  readonly replies: string[] = [];
  readonly opened: Promise<void>;
  readonly closed: Promise<number>;
  private readonly decoder = new TelemetryDecoder();
  private wake: (() => void) | undefined;

  constructor(url: string, headers: Record<string, string> = {}) {
    this.ws = new WebSocket(url, { headers });
    this.opened = new Promise((resolve, reject) => {
      this.ws.once('open', () => resolve());
      this.ws.once('unexpected-response', (_req, res) => reject(new Error(`HTTP ${res.statusCode}`)));
      this.ws.once('error', reject);
    });
    this.closed = new Promise((resolve) => this.ws.once('close', (code) => resolve(code)));
    this.ws.on('message', (data: Buffer, isBinary) => {
      if (!isBinary) {
        this.replies.push(data.toString());
      } else {
        const r = decodePacket(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
        if (!r.ok) {
          this.invalid.push(r.reason);
        } else {
          this.packets.push(r.packet);
          const e = this.decoder.accept(r.packet);
          if (e) this.events.push(e);
        }
      }
      this.wake?.();
    });
  }

  get frames() {
    return this.events.flatMap((e) => (e.kind === 'frame' ? [e.frame] : []));
  }

  /** Sends a command and resolves with its reply and the round-trip time. */
  async command(line: string): Promise<{ reply: string; ms: number }> {
    const n = this.replies.length;
    const t0 = performance.now();
    this.ws.send(line);
    await this.until(() => this.replies.length > n);
    return { reply: this.replies[n]!, ms: performance.now() - t0 };
  }

  async until(cond: () => boolean, timeoutMs = 10_000): Promise<void> {
    const end = Date.now() + timeoutMs;
    while (!cond()) {
      if (Date.now() > end) throw new Error('timed out waiting for the server');
      await new Promise<void>((r) => {
        this.wake = r;
        setTimeout(r, 50);
      });
    }
  }
}
