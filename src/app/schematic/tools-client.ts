/**
 * The page's side of a tools worker (worker/diagram/tools-worker.ts): requests become promises.
 */
import type { Catalogue, Diagnostic, LaidOutDiagram, ToolsReply, ToolsRequest } from '../../../worker/protocol.js';

export interface CatalogueResult {
  readonly catalogue: Catalogue;
  readonly bodies: Readonly<Record<string, string>>;
}

type DistributiveOmit<T, K extends PropertyKey> = T extends unknown ? Omit<T, K> : never;

export class ToolsClient {
  /** Started on the first request: the page's start does not wait on ~2 MB of tools. */
  private started: Worker | undefined;
  private nextId = 1;
  private readonly pending = new Map<number, (reply: ToolsReply) => void>();

  private get worker(): Worker {
    if (this.started) return this.started;
    const w = new Worker(new URL('../../../worker/diagram/tools-worker.ts', import.meta.url), { type: 'module' });
    w.onmessage = (e: MessageEvent<ToolsReply>) => {
      this.pending.get(e.data.id)?.(e.data);
      this.pending.delete(e.data.id);
    };
    w.onerror = (e) => console.error(`tools worker: ${e.message}`);
    return (this.started = w);
  }

  async catalogue(examples: readonly string[]): Promise<CatalogueResult> {
    const r = await this.request({ type: 'catalogue', examples });
    if (r.type !== 'catalogue') throw new Error(`tools worker: ${r.type} for a catalogue`);
    return { catalogue: r.catalogue, bodies: r.bodies };
  }

  async check(xml: string, file: string): Promise<readonly Diagnostic[]> {
    const r = await this.request({ type: 'check', xml, file });
    if (r.type !== 'checked') throw new Error(`tools worker: ${r.type} for a check`);
    return r.diagnostics;
  }

  /** Undefined when the text cannot be read at all. */
  async layout(xml: string, file: string): Promise<LaidOutDiagram | undefined> {
    const r = await this.request({ type: 'layout', xml, file });
    if (r.type !== 'laid-out') throw new Error(`tools worker: ${r.type} for a layout`);
    return r.diagram;
  }

  private request(msg: DistributiveOmit<ToolsRequest, 'id'>): Promise<ToolsReply> {
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.pending.set(id, resolve);
      this.worker.postMessage({ ...msg, id });
    });
  }
}
