/**
 * Where the simulator runs, as the UI sees it: the in-page Web Worker or a remote osk-sim
 * (remote-backend.ts). Both speak the messages of worker/protocol.ts and nothing else.
 */
import type { SimToUi, UiToSim } from '../../worker/protocol.js';

export interface SimBackend {
  /** Shown in the header ("in-page worker", "ws://127.0.0.1:1500/"). */
  readonly label: string;
  /** Whether `load` works (a remote simulator loaded its input on its own command line). */
  readonly canLoad: boolean;
  send(msg: UiToSim): void;
  onMessage(listener: (msg: SimToUi) => void): void;
  close(): void;
}

export class WorkerBackend implements SimBackend {
  readonly label = 'in-page worker';
  readonly canLoad = true;
  private readonly worker = new Worker(new URL('../../worker/sim-worker.ts', import.meta.url), { type: 'module' });

  send(msg: UiToSim): void {
    this.worker.postMessage(msg);
  }

  onMessage(listener: (msg: SimToUi) => void): void {
    this.worker.onmessage = (e: MessageEvent<SimToUi>) => listener(e.data);
    this.worker.onerror = (e) => listener({ type: 'log', level: 'error', text: `Simulator worker failed: ${e.message}` });
  }

  close(): void {
    this.worker.terminate();
  }
}
