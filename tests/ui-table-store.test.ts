// The worker's result table when the browser's file storage fills up mid-run: the run ends with
// a message, and the table still has every row (the file's whole chunks, then the rest in memory).
import { readFileSync } from 'node:fs';
import { afterEach, describe, expect, it, vi } from 'vitest';
import type { SimToUi } from '../worker/protocol.js';
import { serveSimulator } from '../worker/sim-worker.js';

const xml = readFileSync(new URL('../work/Rocket-Stage-Simulation.xml', import.meta.url), 'utf8');
const CAPACITY = 3 << 20;

/** A synchronous access handle over a store of CAPACITY bytes that, like Chromium's, answers a full store with 2^32 - 8. */
class FullingHandle {
  bytes = new Uint8Array(0);
  writes = 0;
  write(data: Uint8Array, { at }: { at: number }): number {
    this.writes++;
    if (at + data.length > CAPACITY) return 2 ** 32 - 8;
    if (at + data.length > this.bytes.length) {
      const grown = new Uint8Array(at + data.length);
      grown.set(this.bytes);
      this.bytes = grown;
    }
    this.bytes.set(data, at);
    return data.length;
  }
  read(buf: Uint8Array, { at }: { at: number }): number {
    buf.set(this.bytes.subarray(at, at + buf.length));
    return buf.length;
  }
  truncate(n: number): void {
    this.bytes = this.bytes.slice(0, n);
  }
  flush(): void {}
  close(): void {}
}

function start() {
  const got: SimToUi[] = [];
  const handle = serveSimulator((m) => got.push(m));
  const until = async (test: (m: SimToUi) => boolean) => {
    for (let t0 = Date.now(); Date.now() - t0 < 20_000; await new Promise((r) => setTimeout(r, 5))) {
      const m = got.find(test);
      if (m) return m;
    }
    throw new Error(`no such message; got ${[...new Set(got.map((x) => x.type))].join(', ')}`);
  };
  const table = async () => {
    handle({ type: 'get-table' });
    return ((await until((m) => m.type === 'table')) as { blob: Blob }).blob.text();
  };
  return { got, handle, until, table };
}

afterEach(() => vi.unstubAllGlobals());

describe('result table in the origin-private file system', () => {
  it('ends the run with a message when the store is full, and keeps every row', async () => {
    const file = new FullingHandle();
    class FileSystemFileHandle {
      async createSyncAccessHandle() {
        return file;
      }
    }
    const dir = { getFileHandle: async () => new FileSystemFileHandle(), removeEntry: async () => {}, keys: async function* () {} };
    vi.stubGlobal('FileSystemFileHandle', FileSystemFileHandle);
    vi.stubGlobal('navigator', { storage: { getDirectory: async () => dir } });

    const full = start();
    full.handle({ type: 'load', xml, file: 'Rocket-Stage-Simulation.xml' });
    full.handle({ type: 'set-pacing', pacing: 'fast' });
    full.handle({ type: 'command', line: 'run', id: 1 });
    const log = (await full.until((m) => m.type === 'log' && m.level === 'error')) as Extract<SimToUi, { type: 'log' }>;
    const end = (await full.until((m) => m.type === 'status' && m.status.state === 'FINISHED')) as Extract<SimToUi, { type: 'status' }>;
    expect(log.source).toBe('table');
    expect(log.text).toBe(`The result table could not be written beyond ${(file.bytes.length / 2 ** 20).toFixed(0)} MB (the store is full). The run was ended at step ${end.status.steps}; Download table gives every row so far.`);
    const text = await full.table();
    // The file kept the chunks it took whole (the table's start); the table goes on past them, to the footer.
    expect(file.writes).toBe(3);
    expect(file.bytes.length).toBeGreaterThan(2 << 20);
    expect(text.startsWith(new TextDecoder().decode(file.bytes))).toBe(true);
    expect(text.length).toBeGreaterThan(file.bytes.length);
    expect(text).toMatch(/\nEnd time: .*\nSimulation duration: .* \n$/);

    // The same steps without a file: the same rows.
    vi.unstubAllGlobals();
    const plain = start();
    plain.handle({ type: 'load', xml, file: 'Rocket-Stage-Simulation.xml' });
    plain.handle({ type: 'set-pacing', pacing: 'fast' });
    plain.handle({ type: 'stop-at', step: end.status.steps });
    plain.handle({ type: 'command', line: 'run', id: 1 });
    await plain.until((m) => m.type === 'hold' && m.reached);
    plain.handle({ type: 'command', line: 'shutdown', id: 2 });
    await plain.until((m) => m.type === 'status' && m.status.state === 'FINISHED');
    const rows = (t: string) => t.slice(t.indexOf('\nMission Time'), t.indexOf('\nEnd time:'));
    expect(rows(text)).toBe(rows(await plain.table()));
  });
});
