/**
 * The module Web Worker that runs the simulator for the browser MMI: it loads an input, drives
 * it with SimRunner and the command engine, and talks to the UI only through protocol.ts.
 * Telemetry is batched (at most one message per ~16 ms, buffers transferred); the result table
 * is streamed to a file in the origin-private file system (memory stays flat over hours) and
 * read back when the UI downloads it, as osk-sim would have written it.
 */
import { loadSimulation, type Simulation } from './kernel/simulation.js';
import { profileByName, type PhysicsName } from './kernel/profile.js';
import { OskInputError } from './kernel/errors.js';
import { SimLog, type LogMessage } from './kernel/log.js';
import type { SimulationApi, TableColumnInfo, TelemetryFrame } from './kernel/simulation-types.js';
import { NUMERIC_TYPES } from './kernel/telemetry-layout.js';
import { SimRunner } from './control/runner.js';
import { SessionCommands } from './control/session.js';
import { PageFiles } from './control/worker-files.js';
import { transferables, type InstanceInfo, type SimToUi, type UiToSim } from './protocol.js';

const BATCH_MS = 16;
/** Copies of one message passed on before further copies are only counted. */
const REPEATS_SHOWN = 3;
const REPEAT_REPORT_MS = 1000;

/** One loaded input and everything that belongs to it. */
class Session {
  readonly runner: SimRunner;
  readonly engine: SessionCommands;
  readonly files: PageFiles;
  private readonly table: TableStore;
  private stopAt: number | undefined;
  private batch = new Batch();
  private timer: ReturnType<typeof setTimeout> | undefined;

  private scriptTimer: ReturnType<typeof setTimeout> | undefined;

  constructor(
    readonly sim: Simulation,
    private readonly post: (msg: SimToUi) => void,
  ) {
    this.runner = new SimRunner(sim);
    this.table = TableStore.create((text, stop) => {
      // Called from inside a step: the run ends once that step's call stack has unwound.
      if (stop) setTimeout(() => this.endRun(text), 0);
      else this.post({ type: 'log', level: 'warn', text, source: 'table' });
    });
    this.files = new PageFiles((file, text) => post({ type: 'state', file, text }));
    this.engine = new SessionCommands(sim, this.runner, this.files);
    this.engine.onScript((script) => {
      script?.onFire(() => (this.scriptTimer ??= setTimeout(() => this.postScript(), 100)));
      this.postScript();
    });
    sim.onTable((chunk) => this.table.add(chunk));
    sim.onFrame((f) => this.frame(f));
    // A subscription (the UI's, or a `subscribe` typed in the console) widens the rows: the
    // rows of the old width go first, then the UI learns of the new columns.
    let known = sim.telemetryColumns.length;
    sim.onLayout((columns) => {
      this.flush();
      for (const column of columns.slice(known)) this.announce(column);
      known = columns.length;
    });
    this.runner.onStatus((status) => {
      this.flush();
      this.post({ type: 'status', status });
    });
  }

  tableBlob(): Promise<Blob> {
    return this.table.blob();
  }

  /** A new column is announced by the layout listener; an existing one is confirmed here. */
  subscribe(instance: string, variable: string): void {
    const before = this.sim.telemetryColumns.length;
    const column = this.sim.subscribe(instance, variable);
    if (this.sim.telemetryColumns.length === before) this.announce(column);
  }

  private announce(column: TableColumnInfo): void {
    this.post({ type: 'subscribed', instance: column.model, variable: column.variable, column });
  }

  /** Sets (or with null clears) the hold; a step already done is refused with a message. */
  setStopAt(step: number | null): void {
    const done = this.runner.status.steps;
    if (step !== null && step <= done) {
      this.postHold(false, `Hold at step ${step} not set: the run is already at step ${done}.`);
      return;
    }
    this.stopAt = step ?? undefined;
    this.postHold(false);
  }

  /** One step, then held: starts a run that has not started, continues a held one. */
  stepOnce(): void {
    const { state, steps } = this.runner.status;
    if (state === 'FINISHED') return;
    this.stopAt = steps + 1;
    this.postHold(false);
    if (state === 'NOT_RUNNING') this.runner.run();
    else if (state === 'PAUSED') this.runner.resume();
  }

  private postHold(reached: boolean, message?: string): void {
    const step = this.stopAt ?? null;
    this.post(message === undefined ? { type: 'hold', step, reached } : { type: 'hold', step, reached, message });
  }

  /** Ends the run (last row and footer) and stops sending. */
  dispose(): void {
    this.runner.shutdown();
    clearTimeout(this.timer);
    clearTimeout(this.scriptTimer);
    this.timer = undefined;
    this.table.dispose();
  }

  /** Ends the run because its table cannot be kept; says why and where. */
  private endRun(reason: string): void {
    this.runner.shutdown();
    this.post({ type: 'log', level: 'error', text: `${reason} The run was ended at step ${this.runner.status.steps}; Download table gives every row so far.`, source: 'table' });
  }

  /** The running script's lines, for the Script panel. */
  postScript(): void {
    clearTimeout(this.scriptTimer);
    this.scriptTimer = undefined;
    const script = this.engine.activeScript;
    if (script) this.post({ type: 'script-progress', file: script.script.file, lines: script.progress() });
  }

  private frame(f: TelemetryFrame): void {
    this.batch.row(f.values.length, f.step, f.timeMs).set(f.values);
    this.timer ??= setTimeout(() => this.flush(), BATCH_MS);
    if (this.stopAt !== undefined && f.step >= this.stopAt) {
      const at = this.stopAt;
      this.stopAt = undefined;
      this.runner.pause();
      this.flush();
      this.postHold(true, `Held at step ${at}.`);
    }
  }

  private flush(): void {
    clearTimeout(this.timer);
    this.timer = undefined;
    const msg = this.batch.take();
    if (msg) this.post(msg);
  }
}

/** Told when the table cannot go where it should: `stop` when the run must end to lose no row. */
export type TableTrouble = (message: string, stop: boolean) => void;

/**
 * The result table as written so far. Long runs write gigabytes: in a browser the text goes to
 * a file of the origin-private file system in 1 MB chunks (a synchronous access handle, which
 * dedicated workers have); without one (Node, old browsers) it is kept in Blobs, which the
 * browser may keep outside the JS heap.
 */
export abstract class TableStore {
  private pending: string[] = [];
  private pendingLength = 0;

  static create(trouble: TableTrouble): TableStore {
    const storage = (globalThis as { navigator?: { storage?: { getDirectory?: () => Promise<FileSystemDirectoryHandle> } } }).navigator?.storage;
    return typeof storage?.getDirectory === 'function' && typeof FileSystemFileHandle !== 'undefined' && 'createSyncAccessHandle' in FileSystemFileHandle.prototype
      ? new OpfsTable(storage.getDirectory(), trouble)
      : new BlobTable();
  }

  add(chunk: string): void {
    this.pending.push(chunk);
    this.pendingLength += chunk.length;
    if (this.pendingLength >= 1 << 20) this.seal();
  }

  /** The whole table so far. */
  async blob(): Promise<Blob> {
    this.seal();
    return this.read();
  }

  dispose(): void {}

  protected seal(): void {
    if (this.pending.length === 0) return;
    this.write(this.pending.join(''));
    this.pending = [];
    this.pendingLength = 0;
  }

  protected abstract write(text: string): void;
  protected abstract read(): Promise<Blob>;
}

class BlobTable extends TableStore {
  private readonly parts = new BlobParts([]);

  protected write(text: string): void {
    this.parts.add(text);
  }

  protected read(): Promise<Blob> {
    return Promise.resolve(this.parts.blob());
  }
}

/** Reads the file back in slices of this many bytes. */
const READ_SLICE = 8 << 20;

export class OpfsTable extends TableStore {
  private handle: FileSystemSyncAccessHandle | undefined;
  /** Text written before the handle opened (the first steps of a run). */
  private early: string[] = [];
  /** Text the file could not take (no file, or the store is full): kept in memory after the file's bytes. */
  private memory: BlobParts | undefined;
  private size = 0;
  private readonly encoder = new TextEncoder();
  private readonly ready: Promise<void>;
  private disposed = false;

  constructor(
    dir: Promise<FileSystemDirectoryHandle>,
    private readonly trouble: TableTrouble,
  ) {
    super();
    const name = `table-${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}.txt`;
    this.ready = (async () => {
      const root = await dir;
      await removeStale(root);
      const file = await root.getFileHandle(name, { create: true });
      const handle = await file.createSyncAccessHandle();
      if (this.disposed) {
        handle.close();
        await root.removeEntry(name);
        return;
      }
      this.handle = handle;
      handle.truncate(0);
      for (const t of this.early) this.write(t);
      this.early = [];
      this.cleanup = async () => {
        handle.close();
        await root.removeEntry(name).catch(() => {});
      };
    })().catch((e: unknown) => {
      this.memory = new BlobParts(this.early);
      this.early = [];
      this.trouble(`The result table is kept in memory: the browser's file storage is not available (${(e as Error).message}).`, false);
    });
  }

  private cleanup: () => Promise<void> = async () => {};

  protected write(text: string): void {
    if (this.memory) return this.memory.add(text);
    if (!this.handle) {
      this.early.push(text);
      return;
    }
    const bytes = this.encoder.encode(text);
    let written: number;
    let reason = 'the store is full';
    try {
      written = this.handle.write(bytes, { at: this.size });
    } catch (e) {
      written = -1;
      reason = (e as Error).message;
    }
    if (written === bytes.length) {
      this.size += written;
      return;
    }
    // Chromium reports a full store as a count of 2^32 - 8 (its "no space" code), not by
    // throwing: the file keeps only whole chunks, and this one waits in memory.
    try {
      this.handle.truncate(this.size);
    } catch {
      // The size we count is what is read back.
    }
    this.memory = new BlobParts([text]);
    this.trouble(`The result table could not be written beyond ${(this.size / 2 ** 20).toFixed(0)} MB (${reason}).`, true);
  }

  protected async read(): Promise<Blob> {
    await this.ready;
    this.seal();
    const handle = this.handle;
    if (!handle) return this.memory?.blob() ?? new Blob(this.early, { type: 'text/plain' });
    handle.flush();
    const parts: BlobPart[] = [];
    for (let at = 0; at < this.size; at += READ_SLICE) {
      const buf = new Uint8Array(Math.min(READ_SLICE, this.size - at));
      handle.read(buf, { at });
      parts.push(buf);
    }
    return this.memory ? this.memory.blob(parts) : new Blob(parts, { type: 'text/plain' });
  }

  override dispose(): void {
    this.disposed = true;
    void this.ready.then(() => this.cleanup());
  }
}

class BlobParts {
  private readonly parts: Blob[];
  constructor(early: readonly string[]) {
    this.parts = early.map((t) => new Blob([t]));
  }
  add(text: string): void {
    this.parts.push(new Blob([text]));
  }
  /** The text kept, after `before` (the file's bytes). */
  blob(before: BlobPart[] = []): Blob {
    return new Blob([...before, ...this.parts], { type: 'text/plain' });
  }
}

/** Tables of earlier pages that ended without cleaning up (a file still open elsewhere stays). */
async function removeStale(root: FileSystemDirectoryHandle): Promise<void> {
  const names: string[] = [];
  for await (const name of (root as unknown as { keys(): AsyncIterable<string> }).keys()) if (name.startsWith('table-')) names.push(name);
  await Promise.all(names.map((n) => root.removeEntry(n).catch(() => {})));
}

/** Rows of one telemetry message, grown as steps arrive. */
class Batch {
  private rows = 0;
  private width = 0;
  private steps = new Float64Array(64);
  private times = new Float64Array(64);
  private values = new Float64Array(0);

  /** The next row's value slots. */
  row(width: number, step: number, timeMs: number): Float64Array {
    if (this.rows === 0) {
      this.width = width;
      if (this.values.length < this.steps.length * width) this.values = new Float64Array(this.steps.length * width);
    }
    if (this.rows === this.steps.length) {
      this.steps = grow(this.steps, this.rows * 2);
      this.times = grow(this.times, this.rows * 2);
      this.values = grow(this.values, this.rows * 2 * width);
    }
    this.steps[this.rows] = step;
    this.times[this.rows] = timeMs;
    const at = this.rows++ * width;
    return this.values.subarray(at, at + width);
  }

  /** The message for the rows so far (its buffers are transferred: start afresh). */
  take(): SimToUi | undefined {
    if (this.rows === 0) return undefined;
    const n = this.rows;
    const msg: SimToUi = {
      type: 'telemetry',
      rows: n,
      width: this.width,
      steps: this.steps.slice(0, n),
      times: this.times.slice(0, n),
      values: this.values.slice(0, n * this.width),
    };
    this.rows = 0;
    return msg;
  }
}

/**
 * Some models log the same warning on every step (e.g. a pipe's temperature jump); at full
 * speed that is thousands a second. The first copies pass, the rest are counted and reported
 * once a second as "(repeated N more times)".
 */
class RepeatGate {
  private readonly seen = new Map<string, { message: LogMessage; copies: number; held: number }>();
  private timer: ReturnType<typeof setTimeout> | undefined;

  constructor(private readonly pass: (m: LogMessage) => void) {}

  accept(m: LogMessage): void {
    const key = `${m.level}\u0000${m.source ?? ''}\u0000${m.text}`;
    const entry = this.seen.get(key) ?? { message: m, copies: 0, held: 0 };
    this.seen.set(key, entry);
    if (++entry.copies <= REPEATS_SHOWN) return this.pass(m);
    entry.held++;
    this.timer ??= setTimeout(() => this.report(), REPEAT_REPORT_MS);
  }

  private report(): void {
    this.timer = undefined;
    for (const e of this.seen.values()) {
      if (e.held === 0) continue;
      this.pass({ ...e.message, text: `${e.message.text} (repeated ${e.held} more times)` });
      e.held = 0;
    }
  }
}

function grow(a: Float64Array, n: number): Float64Array<ArrayBuffer> {
  const b = new Float64Array(n);
  b.set(a);
  return b;
}

/** work/Rocket-Stage-Simulation.xml → Rocket-Stage-Simulation */
function baseName(file: string): string {
  return file.slice(file.lastIndexOf('/') + 1).replace(/\.xml$/i, '');
}

function instancesOf(sim: SimulationApi): InstanceInfo[] {
  return sim.instances.names().flatMap((name) => {
    const inst = sim.instances.get(name);
    if (!inst) return [];
    const variables = Object.entries(inst.variables)
      .filter(([, spec]) => NUMERIC_TYPES.has(spec.type))
      .map(([v, spec]) => (spec.unit === undefined ? { name: v } : { name: v, unit: spec.unit }));
    return [{ name, className: inst.className, variables }];
  });
}

/** The worker's message loop; `post` is the worker's postMessage (injectable for tests). */
export function serveSimulator(post: (msg: SimToUi) => void): (msg: UiToSim) => void {
  let session: Session | undefined;
  let input: { xml: string; file: string; physics: PhysicsName } | undefined;

  /** Loads an input; with a snapshot, restores it into the fresh load (refused: nothing changes). */
  const load = (xml: string, file: string, physics: PhysicsName = 'corrected', snapshot?: { text: string; file: string }) => {
    const log = new SimLog('info');
    // Log lines of a replaced session are dropped; those of a failed load still explain it.
    let live = true;
    const gate = new RepeatGate((m) => {
      if (live) post(m.source === undefined ? { type: 'log', level: m.level, text: m.text } : { type: 'log', level: m.level, text: m.text, source: m.source });
    });
    log.addSink((m) => gate.accept(m));
    let sim: Simulation;
    try {
      sim = loadSimulation(xml, file, { log, profile: profileByName(physics) });
    } catch (e) {
      live = false;
      const message = e instanceof OskInputError ? e.message : `${file}: ${(e as Error).message}`;
      post({ type: 'load-error', file, message });
      return;
    }
    const s = new Session(sim, (msg) => {
      if (session === s) post(msg);
    });
    let restored = '';
    if (snapshot) {
      try {
        s.files.keep(snapshot.file, snapshot.text);
        restored = s.engine.restoreText(snapshot.text, snapshot.file);
      } catch (e) {
        s.dispose();
        post({ type: 'file-error', action: 'restore', message: (e as Error).message });
        return;
      }
    }
    const previous = session;
    // A restore goes on at the speed the user chose; a new input starts at the input's pace.
    if (snapshot && previous) s.runner.setPacing(previous.runner.status.pacing);
    session = s;
    input = { xml, file, physics };
    previous?.dispose();
    post({ type: 'loaded', file, columns: sim.telemetryColumns, instances: instancesOf(sim), intervalMs: sim.time.interval, physics: sim.physics });
    post({ type: 'status', status: s.runner.status });
    if (restored) post({ type: 'log', level: 'info', text: `Restore: ${restored}`, source: 'snapshot' });
    s.postScript();
  };

  return (msg) => {
    if (msg.type === 'load') return load(msg.xml, msg.file, msg.physics);
    if (!session) {
      if (msg.type === 'command') post({ type: 'reply', id: msg.id, text: 'No simulation is loaded.', ok: false });
      return;
    }
    switch (msg.type) {
      case 'command': {
        const reply = session.engine.execute(msg.line);
        post({ type: 'reply', id: msg.id, text: reply.text, ok: reply.ok });
        return;
      }
      case 'set-pacing':
        return session.runner.setPacing(msg.pacing);
      case 'subscribe':
        try {
          session.subscribe(msg.instance, msg.variable);
        } catch (e) {
          post({ type: 'subscribe-error', instance: msg.instance, variable: msg.variable, message: (e as Error).message });
        }
        return;
      case 'stop-at':
        return session.setStopAt(msg.step);
      case 'step':
        return session.stepOnce();
      case 'get-table': {
        const s = session;
        s.tableBlob().then(
          (blob) => post({ type: 'table', file: s.sim.file, blob }),
          (e: unknown) => post({ type: 'log', level: 'error', text: `The result table could not be read back: ${(e as Error).message}`, source: 'table' }),
        );
        return;
      }
      case 'save-state':
        try {
          return post({ type: 'state', file: `${baseName(session.sim.file)}-step${session.sim.steps}.json`, text: session.engine.snapshot() });
        } catch (e) {
          return post({ type: 'file-error', action: 'save', message: (e as Error).message });
        }
      case 'restore-state':
        return input && load(input.xml, input.file, input.physics, msg);
      case 'script':
        try {
          session.files.keep(msg.file, msg.text);
          session.engine.loadScript(msg.text, msg.file);
        } catch (e) {
          post({ type: 'file-error', action: 'script', message: (e as Error).message });
        }
        return;
      case 'get-recording':
        return post({ type: 'recording', file: `${baseName(session.sim.file)}-commands.txt`, text: session.engine.recorder.script() });
    }
  };
}

// Started as a worker (not imported by a test): wire the loop to the worker's message port.
if (typeof WorkerGlobalScope !== 'undefined' && self instanceof WorkerGlobalScope) {
  const scope = self as unknown as DedicatedWorkerGlobalScope;
  const handle = serveSimulator((msg) => scope.postMessage(msg, transferables(msg)));
  scope.onmessage = (e: MessageEvent<UiToSim>) => handle(e.data);
}
