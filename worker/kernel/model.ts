/**
 * The model contract: every model is one class with a static `descriptor` that declares its
 * ports, variables and callables. The kernel, the XML reader and the command engine work only
 * through the descriptor, so a model file never touches kernel internals.
 *
 * Variables live as plain fields on the model object, named as in OSK 3.7, so `get`/`set`,
 * the provider/subscriber table and the result table address them by name. A model class
 * extends `defineModel({...})`: the definition is the only place a variable or port is named;
 * the fields (with their TypeScript types) and their initial values come from it.
 */
import type { AnalogPort, FluidPort, PortType } from './ports.js';
import type { TimeHandler } from './time-handler.js';
import type { SimLog } from './log.js';
import type { Quirks } from './profile.js';

/** Java field types that OSK models use; `help` prints them with their Java names. */
export type VarType = 'double' | 'int' | 'long' | 'boolean' | 'String' | 'double[]' | 'int[]';

export type Access = 'manipulatable' | 'readable';

export interface VariableSpec {
  readonly type: VarType;
  readonly access: Access;
  /** Unit of the value as stored (internal), e.g. 'Pa'. */
  readonly unit?: string;
  /** Unit the XML gives, where init() converts it (e.g. 'bar' for a value stored in Pa). */
  readonly xmlUnit?: string;
  /** Fixed array length (arrays only). */
  readonly length?: number;
  /** Value before the input file sets it (default 0, null for strings, zeros for arrays). */
  readonly initial?: number | string | boolean | readonly number[];
  /** One line for `help` and docs/models.md. */
  readonly description?: string;
}

export interface PortSpec {
  readonly type: PortType;
  /** 'in' = upstream side of the model, 'out' = downstream side (for documentation and checks). */
  readonly direction: 'in' | 'out';
  /** A port the model can run without (none of the OSK 3.7 models has one). */
  readonly optional?: boolean;
  /** One line for `help` and docs/models.md. */
  readonly description?: string;
}

export interface ModelDescriptor {
  /** OSK Java class name, e.g. 'org.opensimkit.models.rocketpropulsion.HPBottleT1'. */
  readonly className: string;
  /** Solver constants of the OSK class (BaseModel fields). */
  readonly type: string;
  readonly solver: string;
  readonly maxIntegStepSize: number;
  readonly minIntegStepSize: number;
  /** In the time-step list (TIMESTEP = 1). */
  readonly timeStep: boolean;
  /** In the regulation-step list (REGULSTEP = 1). */
  readonly regulStep: boolean;
  readonly ports: Readonly<Record<string, PortSpec>>;
  readonly variables: Readonly<Record<string, VariableSpec>>;
  /** No-argument methods callable by the `call` command, besides `init`. */
  readonly callables?: readonly string[];
  /** One line for `help <instance>`. */
  readonly summary?: string;
}

/** What a model may use from the simulator. */
export interface ModelContext {
  readonly time: TimeHandler;
  readonly log: SimLog;
  /** Integrator tolerances: SimKernel relAccuracy/absAccuracy, or 0.05 under `quirks.fixedAccuracy`. */
  readonly epsrel: number;
  readonly epsabs: number;
  /** Which of OSK 3.7's quirks to reproduce (the simulation's physics profile). */
  readonly quirks: Quirks;
  /** All models of the system (filled once the system is built): for links such as the structure's on-board mass. */
  readonly models: readonly Model[];
}

/** Return codes of the step methods, as in OSK: 0 fine, -1 iterate again, 1 (or other) error. */
export const STEP_OK = 0;
export const STEP_AGAIN = -1;
export const STEP_ERROR = 1;

/** OSK's "no demand" marker written into upstream boundary pressure/temperature. */
export const NO_BOUNDARY = -999999.99;

/** Variables every OSK model has (BaseModel). */
export const BASE_VARIABLES: Readonly<Record<string, VariableSpec>> = {
  description: { type: 'String', access: 'manipulatable', description: 'Free text from the input file' },
  type: { type: 'String', access: 'manipulatable', description: 'Model type name' },
  name: { type: 'String', access: 'readable', description: 'Instance name from the input file' },
  numSolverType: { type: 'String', access: 'readable', description: 'Numerical solver of the model' },
  maxIntegStepSize: { type: 'double', access: 'readable', unit: 's', description: 'Largest integration step' },
  minIntegStepSize: { type: 'double', access: 'readable', unit: 's', description: 'Smallest integration step' },
  rStep: { type: 'int', access: 'readable', description: '1 if the model joins the regulation-step list' },
  tStep: { type: 'int', access: 'readable', description: '1 if the model joins the time-step list' },
};

export abstract class Model {
  description: string | null = null;
  type: string;
  readonly name: string;
  readonly numSolverType: string;
  readonly maxIntegStepSize: number;
  readonly minIntegStepSize: number;
  readonly rStep: number;
  readonly tStep: number;
  protected readonly ctx: ModelContext;

  constructor(name: string, ctx: ModelContext) {
    const d = (this.constructor as ModelClass).descriptor;
    this.name = name;
    this.ctx = ctx;
    this.type = d.type;
    this.numSolverType = d.solver;
    this.maxIntegStepSize = d.maxIntegStepSize;
    this.minIntegStepSize = d.minIntegStepSize;
    this.rStep = d.regulStep ? 1 : 0;
    this.tStep = d.timeStep ? 1 : 0;
  }

  /** Runs once after the model's XML variables are set (and again on `call <model> init`). */
  init(): void {}
  /** Runs once when the run starts, before the initial boundary iteration: all models are built and initialised. */
  start(): void {}
  timeStep(_time: number, _dt: number): number {
    return STEP_OK;
  }
  regulStep(): number {
    return STEP_OK;
  }
  iterationStep(): number {
    return STEP_OK;
  }
  backIterStep(): number {
    return STEP_OK;
  }
}

export interface ModelClass {
  new (name: string, ctx: ModelContext): Model;
  readonly descriptor: ModelDescriptor;
}

/** All variables of a model class: the base fields and its own. */
export function allVariables(d: ModelDescriptor): Record<string, VariableSpec> {
  return { ...BASE_VARIABLES, ...d.variables };
}

// ---- Declaring a model: one definition gives the descriptor, the typed fields and their values.

type ValueOf<T extends VarType> = T extends 'String'
  ? string | null
  : T extends 'boolean'
    ? boolean
    : T extends 'double[]' | 'int[]'
      ? number[]
      : number;
type PortOf<T extends PortType> = T extends 'AnalogPort' ? AnalogPort : FluidPort;

type VariableSpecs = Readonly<Record<string, VariableSpec>>;
type PortSpecs = Readonly<Record<string, PortSpec>>;

/** The fields a set of variable declarations gives a model, typed by the declared VarType. */
export type VariableFields<V extends VariableSpecs> = { -readonly [K in keyof V]: ValueOf<V[K]['type']> };
/** The port fields (assigned by the kernel when the input file connects them). */
export type PortFields<P extends PortSpecs> = { -readonly [K in keyof P]: PortOf<P[K]['type']> };

/** The kernel lists a model joins besides the iteration meshes (OSK's TIMESTEP / REGULSTEP). */
export type StepList = 'timeStep' | 'regulStep';

export interface ModelDefinition<V extends VariableSpecs, P extends PortSpecs> {
  readonly className: string;
  /** OSK's `type` string; default: the last part of className. */
  readonly type?: string;
  /** OSK's numerical solver name and integration step limits [s] (BaseModel fields). */
  readonly solver: { readonly name: string; readonly maxStep: number; readonly minStep: number };
  readonly lists: readonly StepList[];
  readonly summary: string;
  readonly ports: P;
  readonly variables: V;
  readonly callables?: readonly string[];
}

type AbstractModelClass = abstract new (name: string, ctx: ModelContext) => Model;

/** Fields a shared base class (GasLineElement, TwoChannelController) needs its subclasses to declare. */
type RequiredBy<B> = B extends { readonly requires?: infer R } ? R : unknown;
/** Compiles only if the definition declares every field the base class works with. */
type CoversBase<V extends VariableSpecs, P extends PortSpecs, B> =
  VariableFields<V> & PortFields<P> extends RequiredBy<B>
    ? unknown
    : { readonly missingForBase: Exclude<keyof RequiredBy<B>, keyof V | keyof P> };

/** The class `defineModel` returns: extend it and write the methods. */
export type DefinedModel<V extends VariableSpecs, P extends PortSpecs, B extends AbstractModelClass> = (abstract new (
  name: string,
  ctx: ModelContext,
) => InstanceType<B> & VariableFields<V> & PortFields<P>) & { readonly descriptor: ModelDescriptor };

/**
 * A model base class from its definition. The constructor assigns every variable (then every
 * port, unconnected) in declaration order, so all instances of a class share one object shape.
 * `base` is a shared abstract model (e.g. GasLineElement) whose own fields come first.
 */
export function defineModel<const V extends VariableSpecs, const P extends PortSpecs, B extends AbstractModelClass = typeof Model>(
  def: ModelDefinition<V, P> & CoversBase<V, P, B>,
  base?: B,
): DefinedModel<V, P, B> {
  const descriptor: ModelDescriptor = {
    className: def.className,
    type: def.type ?? def.className.slice(def.className.lastIndexOf('.') + 1),
    solver: def.solver.name,
    maxIntegStepSize: def.solver.maxStep,
    minIntegStepSize: def.solver.minStep,
    timeStep: def.lists.includes('timeStep'),
    regulStep: def.lists.includes('regulStep'),
    summary: def.summary,
    ports: def.ports,
    variables: def.variables,
    ...(def.callables ? { callables: def.callables } : {}),
  };
  const variables = Object.entries(def.variables);
  const ports = Object.keys(def.ports);
  const Base = (base ?? Model) as AbstractModelClass;
  abstract class Defined extends Base {
    static readonly descriptor = descriptor;
    constructor(name: string, ctx: ModelContext) {
      super(name, ctx);
      const fields = this as unknown as Record<string, unknown>;
      for (const [field, spec] of variables) fields[field] = initialValue(spec);
      for (const field of ports) fields[field] = undefined;
    }
  }
  return Defined as unknown as DefinedModel<V, P, B>;
}

/**
 * A fresh initial value: arrays are new per instance (the kernel may share them by reference),
 * and packed: V8 boxes each element read from a holey array (`new Array(n).fill(0)`).
 */
export function initialValue(spec: VariableSpec): unknown {
  const v = spec.initial;
  if (spec.type === 'double[]' || spec.type === 'int[]') {
    const fill = typeof v === 'number' ? v : 0;
    return Array.isArray(v) ? [...v] : Array.from({ length: spec.length ?? 0 }, () => fill);
  }
  if (v !== undefined) return v;
  if (spec.type === 'String') return null;
  return spec.type === 'boolean' ? false : 0;
}

type Spec<T extends VarType> = VariableSpec & { readonly type: T };

interface ScalarOptions {
  /** Unit the XML gives, where init() converts it. */
  readonly xmlUnit?: string;
  readonly initial?: number;
}

type SpecExtras = Pick<VariableSpec, 'xmlUnit' | 'length' | 'initial'>;

function declare<T extends VarType>(type: T, access: Access, unit: string, description: string, extra: SpecExtras): Spec<T> {
  return { type, access, ...(unit ? { unit } : {}), description, ...extra };
}

function builders(access: Access) {
  return {
    /** A double; unit '' for dimensionless. */
    double: (unit: string, description: string, opts: ScalarOptions = {}): Spec<'double'> =>
      declare('double', access, unit, description, opts),
    int: (description: string, initial?: number): Spec<'int'> =>
      declare('int', access, '', description, initial === undefined ? {} : { initial }),
    string: (description: string): Spec<'String'> => declare('String', access, '', description, {}),
    /** A double[] of fixed length (zeros unless `initial` is given). */
    array: (length: number, unit: string, description: string, initial?: readonly number[]): Spec<'double[]'> =>
      declare('double[]', access, unit, description, initial ? { length, initial } : { length }),
  };
}

/** Variables the input file, `--set` and the `set` command may write (OSK's @Manipulatable). */
export const manipulatable = builders('manipulatable');
/** Variables that can only be read, logged and plotted (OSK's @Readable). */
export const readable = builders('readable');
