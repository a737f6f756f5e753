/**
 * A loaded simulation stepped exactly as OSK 3.7's SeqModSim: time steps in alphabetical
 * model order, provider/subscriber copies, regulation steps, the mesh iteration, the clock
 * update, then the table row and the telemetry frame.
 */
import { readOskXml } from './xml-reader.js';
import { buildSystem, type BuiltSystem, type LoggedColumn } from './build.js';
import { OskRunError } from './errors.js';
import { SimLog } from './log.js';
import type { Model, ModelClass } from './model.js';
import { MAX_MESH_DEPTH, Mesh } from './mesh.js';
import { TableWriter, type TableColumn, type TablePosition } from './table-writer.js';
import type { InstanceRegistry, SimState, SimulationApi, TableColumnInfo, TelemetryFrame } from './simulation-types.js';
import type { SimConfig } from './config.js';
import { TelemetryLayout, addListener } from './telemetry-layout.js';
import { compileFiniteCheck } from './field-reads.js';
import { CORRECTED_PROFILE, type PhysicsName, type SimulationProfile } from './profile.js';

export const PROGRAM_NAME = 'osk-web 0.1.0 (OpenSimKit 3.7 compatible)';

export interface LoadOptions {
  /** Model library and quirks; `corrected` physics unless given. */
  readonly profile?: SimulationProfile;
  readonly sets?: readonly string[];
  readonly lenient?: boolean;
  readonly log?: SimLog;
  readonly programName?: string;
  /** Wall clock in ms for the table's start/end lines (injectable for reproducible files). */
  readonly now?: () => number;
  /** Line ending of the result table; OSK writes the platform's. */
  readonly newline?: '\n' | '\r\n';
}

export function loadSimulation(xmlText: string, file: string, options: LoadOptions = {}): Simulation {
  const sim = new Simulation(readOskXml(xmlText, file), options);
  sim.inputText = xmlText;
  return sim;
}

/** What a snapshot keeps of the run itself (worker/control/snapshot.ts keeps the models). */
export interface RunPosition {
  readonly state: SimState;
  readonly steps: number;
  readonly simTime: number;
  readonly table: TablePosition;
}

type Fields = Record<string, unknown>;

/** Returns the first non-finite double variable of a model ("x" or "x[3]"), or null. */
type FiniteProbe = (model: object) => string | null;

interface FiniteCheck {
  readonly model: Model;
  readonly probe: FiniteProbe;
}

export class Simulation implements SimulationApi {
  readonly file: string;
  readonly log: SimLog;
  readonly columns: readonly TableColumnInfo[];
  readonly system: BuiltSystem;
  readonly profile: SimulationProfile;
  private readonly missionStartMs: number;
  /** The input file's text, as loaded (a snapshot records its hash). */
  inputText = '';
  private _state: SimState = 'NOT_RUNNING';
  private _steps = 0;
  /** OSK's `time`: start-of-step epoch seconds, accumulated by += dt as the Java loop does. */
  private simTime = 0;
  private readonly table: TableWriter;
  private readonly frameListeners: ((f: TelemetryFrame) => void)[] = [];
  private readonly tableListeners: ((chunk: string) => void)[] = [];
  private readonly boundaryListeners: (() => void)[] = [];
  private readonly finiteChecks: FiniteCheck[];
  /** The logged doubles no model probe covers (ports, the kernel), and their check. */
  private readonly otherLogged: readonly LoggedColumn[];
  private readonly otherLoggedCheck: () => number;
  private readonly logged: readonly LoggedColumn[];
  private readonly layout: TelemetryLayout;
  /**
   * Values of the last finite state, written as the end row when a state turns non-finite
   * (only the logged prefix is read back; subscriptions make the frames longer).
   */
  private frameValues: Float64Array;
  private lastFiniteValues: Float64Array;
  private frozen = false;
  /** The starting state was already non-finite: the table holds no row at all. */
  private noFiniteState = false;

  constructor(config: SimConfig, options: LoadOptions = {}) {
    this.file = config.file;
    this.log = options.log ?? new SimLog();
    this.profile = options.profile ?? CORRECTED_PROFILE;
    this.system = buildSystem(config, { sets: options.sets ?? [], lenient: options.lenient ?? false, log: this.log, profile: this.profile });
    this.missionStartMs = this.system.time.getSimulatedMissionTime();
    this.logged = this.system.columns;
    this.layout = new TelemetryLayout(
      this.system.instances,
      this.logged.map((c) => ({ column: c.spec.unit === undefined ? { header: c.header, model: c.model, variable: c.variable } : { header: c.header, model: c.model, variable: c.variable, unit: c.spec.unit }, target: c.target })),
    );
    this.columns = this.layout.columns;
    this.frameValues = new Float64Array(this.logged.length);
    this.lastFiniteValues = new Float64Array(this.logged.length);
    this.finiteChecks = collectFiniteChecks(this.system.models);
    this.otherLogged = this.logged.filter((c) => c.spec.type === 'double' && !probedByModel(c, this.system.models));
    this.otherLoggedCheck = compileFiniteCheck(this.otherLogged);

    const lo = config.logOutput;
    const k = this.system.kernel;
    const tableColumns: TableColumn[] = this.logged.map((c, i) => ({
      header: c.header,
      format: c.format,
      javaType: c.spec.type as TableColumn['javaType'],
      read: () => (this.frozen && isNumeric(c) ? fromFrame(c, this.lastFiniteValues[i]!) : c.target[c.variable]) as number | string | boolean | null,
    }));
    this.table = new TableWriter(
      {
        delimiter: lo?.delimiter ?? '\\t',
        alignHeader: lo?.alignHeader ?? false,
        factor: lo?.factor ?? 1,
        systemDescription: k.systemDescription,
        caseDescription: k.caseDescription,
        noteDescription: k.noteDescription,
        programName: `${options.programName ?? PROGRAM_NAME}, physics ${this.profile.name}`,
        newline: options.newline ?? '\n',
        now: options.now ?? Date.now,
        write: (chunk) => {
          for (const l of this.tableListeners) l(chunk);
        },
        ...(lo && !this.profile.quirks.logOutputWindowIgnored ? { inWindow: () => this.inLogWindow(lo.start, lo.end) } : {}),
      },
      tableColumns,
    );
  }

  get time() {
    return this.system.time;
  }
  get physics(): PhysicsName {
    return this.profile.name;
  }
  get instances(): InstanceRegistry {
    return this.system.instances;
  }
  get state(): SimState {
    return this._state;
  }
  get steps(): number {
    return this._steps;
  }
  get telemetryColumns(): readonly TableColumnInfo[] {
    return this.layout.columns;
  }

  onFrame(listener: (frame: TelemetryFrame) => void): () => void {
    return addListener(this.frameListeners, listener);
  }
  onTable(listener: (chunk: string) => void): () => void {
    return addListener(this.tableListeners, listener);
  }
  onLayout(listener: (columns: readonly TableColumnInfo[]) => void): () => void {
    return this.layout.onLayout(listener);
  }
  subscribe(instance: string, variable: string): TableColumnInfo {
    return this.layout.subscribe(instance, variable);
  }
  /**
   * Called at every step boundary, before the step's work (time-tagged scripts fire here); a
   * listener that pauses or finishes the run makes step() return without stepping.
   */
  onBoundary(listener: () => void): () => void {
    return addListener(this.boundaryListeners, listener);
  }

  position(): RunPosition {
    return { state: this._state, steps: this._steps, simTime: this.simTime, table: this.table.position() };
  }

  /**
   * Continues at a snapshot's position once snapshot.ts has restored the models, ports and clock:
   * held (PAUSED) at that step, or NOT_RUNNING for a snapshot taken before the run began.
   */
  resumeAt(p: RunPosition): void {
    const started = p.state !== 'NOT_RUNNING';
    this.table.resume(p.table, started && this._state === 'NOT_RUNNING');
    this._steps = p.steps;
    this.simTime = p.simTime;
    this._state = started ? 'PAUSED' : 'NOT_RUNNING';
    if (started) this.emitFrame();
  }

  read(instance: string, variable: string): unknown {
    const inst = this.instances.get(instance);
    if (!inst) throw new Error(`The instance "${instance}" is unknown!`);
    if (!Object.hasOwn(inst.variables, variable)) throw new Error(`The field "${variable}" does not exist in class "${inst.className}"!`);
    return (inst.target as Fields)[variable];
  }

  start(): void {
    if (this._state !== 'NOT_RUNNING') throw new Error(`cannot start: the simulation is ${this._state}`);
    this._state = 'RUNNING';
    this.simTime = this.system.time.getSimulatedMissionTimeAsDouble();
    this.log.info('Starting simulation...', 'SimKernel');
    this.table.writeHeader();
    for (const m of this.system.models) m.start();
    // `quirks.firstStepFromUnsetState`: OSK 3.7 first copies the provider/subscriber table after step 1.
    if (!this.profile.quirks.firstStepFromUnsetState) this.system.providerSubscriber.calc();
    this.log.info('Initial system boundary condition iteration...', 'SimKernel');
    let converged = false;
    try {
      converged = this.iterateMeshes();
    } catch (e) {
      this.failOnDefect(e, undefined, 'the initial iteration');
    }
    const bad = this.findNonFinite();
    if (bad) {
      this.noFiniteState = true;
      const value = this.valueOf(bad.model, bad.what);
      this.fail(`Model '${bad.model}': variable ${bad.what} is ${value} in the starting state (after init and the initial iteration); run stopped, the table holds no rows.`, bad.model, bad.what);
    }
    // OSK 3.7: a failed initial iteration skips the first row but does not stop the run.
    if (converged) this.table.writeFirstRow();
    this.emitFrame();
  }

  step(): void {
    if (this._state !== 'RUNNING') throw new Error(`cannot step: the simulation is ${this._state}`);
    for (const l of this.boundaryListeners) {
      l();
      if (this._state !== 'RUNNING') return;
    }
    const time = this.simTime;
    // Read each step: `set timeHandler stepSize` between steps changes the step length.
    const dt = this.system.time.stepSize / 1000;
    // A model that throws (a defect, not a step error code) still ends the run cleanly.
    let current: Model | undefined;
    try {
      for (const m of this.system.timeStepModels) {
        current = m;
        if (m.timeStep(time, dt) !== 0) this.fail(`Model '${m.name}' - timestep error! time: ${time}`, m.name);
      }
      current = undefined;
      this.system.providerSubscriber.calc();
      for (const m of this.system.regulStepModels) {
        current = m;
        if (m.regulStep() !== 0) this.fail(`Model '${m.name}' - regulation step error!`, m.name);
      }
      current = undefined;
      if (!this.iterateMeshes()) this.fail('Mesh iteration failed.');
    } catch (e) {
      this.failOnDefect(e, current, `step ${this._steps + 1}`);
    }
    this.system.time.update();
    this._steps++;
    this.checkFinite();
    this.table.afterStep();
    this.simTime = time + dt;
    this.emitFrame();
  }

  pause(): void {
    if (this._state === 'RUNNING') this._state = 'PAUSED';
  }
  resume(): void {
    if (this._state === 'PAUSED') this._state = 'RUNNING';
  }

  finish(): void {
    if (this._state === 'FINISHED') return;
    if (this._state === 'NOT_RUNNING') this.table.writeHeader();
    // A command (`call X init`, a set) between steps can leave a non-finite state: the last row is the last finite frame.
    else if (!this.frozen && !this.noFiniteState) {
      const bad = this.findNonFinite();
      if (bad) {
        this.frozen = true;
        this.log.warn(`Model '${bad.model}': variable ${bad.what} is ${this.valueOf(bad.model, bad.what)} at the end; the last row holds the last finite state (step ${this._steps}).`, bad.model);
      }
    }
    this.table.writeEnd(!this.noFiniteState);
    this._state = 'FINISHED';
    this.log.info('Computation finished.', 'SimKernel');
  }

  /** Mesh passes of the last iteration, per top mesh (diagnostics). */
  meshPasses(): number[] {
    return this.system.topMeshes.map((m) => m.lastPasses);
  }

  /** logOutput's start/end [s], counted from the mission start time (manual §8.7). */
  private inLogWindow(start: number, end: number): boolean {
    const elapsed = (this.system.time.getSimulatedMissionTime() - this.missionStartMs) / 1000;
    return elapsed >= start && elapsed <= end;
  }

  private iterateMeshes(): boolean {
    for (const mesh of this.system.topMeshes) if (mesh.iterationStep() === 1) return false;
    return true;
  }

  /** A model threw (a defect, not an OSK error code): the run ends as for a failed step. */
  private failOnDefect(e: unknown, current: Model | undefined, where: string): never {
    if (e instanceof OskRunError) throw e;
    const name = (current ?? activeModel(this.system.topMeshes))?.name;
    this.fail(`Model '${name ?? '?'}' failed in ${where}: ${e instanceof Error ? e.message : String(e)}`, name);
  }

  /** Ends the run; the host reports the error (it is not logged here, to be said once). */
  private fail(message: string, model?: string, variable?: string): never {
    this.finish();
    throw new OskRunError(message, model, variable);
  }

  private checkFinite(): void {
    const bad = this.findNonFinite();
    if (bad) this.failNonFinite(bad.model, bad.what);
  }

  /** The first non-finite double of a model, or of a logged column (a port, the kernel). */
  private findNonFinite(): { model: string; what: string } | null {
    for (const c of this.finiteChecks) {
      const what = c.probe(c.model);
      if (what !== null) return { model: c.model.name, what };
    }
    const i = this.otherLoggedCheck();
    return i < 0 ? null : { model: this.otherLogged[i]!.model, what: this.otherLogged[i]!.variable };
  }

  private valueOf(model: string, what: string): unknown {
    const m = /^([\w$]+)(?:\[(\d+)\])?$/.exec(what)!;
    const raw = (this.instances.get(model)!.target as Fields)[m[1]!];
    return m[2] === undefined ? raw : (raw as number[])[Number(m[2])];
  }

  private failNonFinite(model: string, what: string): never {
    const value = this.valueOf(model, what);
    this.frozen = true;
    this.fail(`Model '${model}': variable ${what} became ${value} in step ${this._steps}; run stopped, the table ends with the last finite state (step ${this._steps - 1}).`, model, what);
  }

  private emitFrame(): void {
    const width = this.layout.columns.length;
    // Grows only after a subscription (every slot is written below; nothing to copy).
    if (this.frameValues.length !== width) this.frameValues = new Float64Array(width);
    const values = this.frameValues;
    this.layout.read(values);
    const timeMs = this.system.time.simulatedMissionTime;
    // Double buffer: the previous frame's values become the fallback for a non-finite step.
    this.frameValues = this.lastFiniteValues;
    this.lastFiniteValues = values;
    if (this.frameListeners.length === 0) return;
    const frame: TelemetryFrame = { step: this._steps, timeMs, values };
    for (const l of this.frameListeners) l(frame);
  }
}

function isNumeric(c: LoggedColumn): boolean {
  return c.spec.type !== 'String';
}

function fromFrame(c: LoggedColumn, v: number): number | boolean {
  return c.spec.type === 'boolean' ? v !== 0 : v;
}

const probes = new WeakMap<object, FiniteProbe>();

/**
 * One compiled probe per model class: fixed property names keep the reads monomorphic, which
 * makes checking every double of every model after each step cheap.
 */
function finiteProbe(cls: ModelClass): FiniteProbe {
  let probe = probes.get(cls);
  if (probe) return probe;
  // `typeof x !== 'number' || x - x !== 0` is !Number.isFinite(x) (x - x is 0 for every finite
  // x, NaN for NaN and ±Infinity) without a call: in a cold process the probes run in V8's
  // interpreter and baseline code for hundreds of steps, where each call costs.
  const body: string[] = ['let x;'];
  const notFinite = "typeof x !== 'number' || x - x !== 0";
  for (const [field, spec] of Object.entries(cls.descriptor.variables)) {
    const key = JSON.stringify(field);
    if (spec.type === 'double') body.push(`x = m[${key}]; if (${notFinite}) return ${key};`);
    if (spec.type === 'double[]') body.push(`for (let i = 0, a = m[${key}]; i < a.length; i++) { x = a[i]; if (${notFinite}) return ${key} + '[' + i + ']'; }`);
  }
  body.push('return null;');
  probe = new Function('m', body.join('\n')) as FiniteProbe;
  probes.set(cls, probe);
  return probe;
}

/** A logged double of a model that its class probe checks (a declared double variable). */
function probedByModel(c: LoggedColumn, models: readonly Model[]): boolean {
  const model = models.find((m) => (m as object) === c.target);
  return model !== undefined && (model.constructor as ModelClass).descriptor.variables[c.variable]?.type === 'double';
}

function collectFiniteChecks(models: readonly Model[]): FiniteCheck[] {
  return models.map((model) => ({ model, probe: finiteProbe(model.constructor as ModelClass) }));
}

/**
 * The model a mesh iteration was calling when it threw (the chain of still-active meshes). The
 * builder refuses nested cycles; the walk is bounded anyway, as it runs while reporting a failure.
 */
function activeModel(meshes: readonly Mesh[]): Model | undefined {
  for (const mesh of meshes) {
    let item: Mesh | Model | null = mesh.active;
    for (let depth = 0; item instanceof Mesh && depth <= MAX_MESH_DEPTH; depth++) item = item.active;
    if (item && !(item instanceof Mesh)) return item;
  }
  return undefined;
}
