/**
 * Backward-pass (boundary demand) handling shared by the helium-side models (docs/architecture.md, "One step"): a
 * downstream model asks for a mass flow and marks pressure/temperature as "no demand".
 */
import { manipulatable, readable, Model, NO_BOUNDARY, STEP_ERROR, STEP_OK } from '../../kernel/model.js';
import type { Access, PortFields, PortSpec, VariableFields } from '../../kernel/model.js';
import type { FluidPort } from '../../kernel/ports.js';
import type { SimLog } from '../../kernel/log.js';
import { heliumState } from '../../physics/helium.js';
import { ALPHA_IO, RE_CLAMPED, RE_MAX, gasWallAlphaStored, lengthFactor } from '../../physics/gas-heat-transfer.js';

/**
 * True (after logging OSK's messages) if the downstream side demands a pressure or temperature,
 * which these models cannot deliver. `where` is OSK's port wording, e.g. "port 1" or "left port".
 */
export function rejectsBoundaryDemand(out: FluidPort, where: string, model: string, log: SimLog): boolean {
  let bad = false;
  if (out.boundaryPressure >= 0.0) {
    log.info(`Error! Comp. '${model}': Pressure request on ${where} cannot be handled!`, model);
    bad = true;
  }
  if (out.boundaryTemperature >= 0.0) {
    log.info(`Error! Comp. '${model}': Temp. request on ${where} cannot be handled!`, model);
    bad = true;
  }
  return bad;
}

/** Passes a mass-flow demand upstream with "no demand" for pressure and temperature. */
export function demandMassflow(inPort: FluidPort, fluid: string | null, massflow: number): void {
  inPort.setBoundary(fluid, NO_BOUNDARY, NO_BOUNDARY, massflow);
}

/** The two gas ports of a one-in, one-out line element. */
export const GAS_LINE_PORTS = {
  inputPort: { type: 'PureGasPort', direction: 'in', description: 'Gas inlet' },
  outputPort: { type: 'PureGasPort', direction: 'out', description: 'Gas outlet' },
} as const satisfies Readonly<Record<string, PortSpec>>;

/** Geometry and wall heat capacity every gas line element has. */
export const LINE_GEOMETRY_VARIABLES = {
  innerDiameter: manipulatable.double('m', 'Inner diameter'),
  length: manipulatable.double('m', 'Length'),
  specificHeatCapacity: manipulatable.double('J/(kg*K)', 'Specific heat capacity of the wall or housing'),
};

/** Inlet and outlet state copies; OSK annotates them differently per class. */
export function lineStateVariables(access: Access) {
  const b = access === 'readable' ? readable : manipulatable;
  return {
    pin: b.double('Pa', 'Inlet pressure'),
    tin: b.double('K', 'Inlet temperature'),
    mfin: b.double('kg/s', 'Inlet mass flow'),
    pout: b.double('Pa', 'Outlet pressure'),
    tout: b.double('K', 'Outlet temperature'),
  };
}

/** The downstream demand as last passed upstream (backward pass). */
export const UP_BACKITER_VARIABLES = {
  pUpBackiter: manipulatable.double('Pa', 'Pressure demand passed upstream'),
  tUpBackiter: manipulatable.double('K', 'Temperature demand passed upstream'),
  mfUpBackiter: manipulatable.double('kg/s', 'Mass flow demand passed upstream'),
};

/** The variables and ports GasLineElement works with; a subclass's definition includes them. */
type GasLineFields = VariableFields<typeof LINE_GEOMETRY_VARIABLES & ReturnType<typeof lineStateVariables> & typeof UP_BACKITER_VARIABLES> &
  PortFields<typeof GAS_LINE_PORTS>;

// Declaration merging types the fields that the subclass's definition creates.
export interface GasLineElement extends GasLineFields {}

/** A one-in, one-out gas element (pipe, filter, regulator): the downstream demand goes straight up. */
export abstract class GasLineElement extends Model {
  /** What a subclass's definition must declare (checked by defineModel). */
  declare static readonly requires?: GasLineFields;
  /** Wall-to-gas heat transfer coefficient of the last iteration [W/(m²·K)]. */
  alfa = 0;
  /** Helium properties of the last evaluation, reused to avoid allocation. */
  protected readonly gas = heliumState();
  /** lengthFactor (Gnielinski's (d/l)^(2/3)) of the diameter and length it was computed for. */
  private lengthTerm = 0;
  private lengthTermD = NaN;
  private lengthTermL = NaN;
  /** The alfa of the last evaluation, and the Re, η and λ it is for. */
  private alfaOf = 0;
  private alfaRe = NaN;
  private alfaEta = NaN;
  private alfaLambda = NaN;

  /** Copies the inlet state into pin/tin/mfin; returns the fluid. */
  protected readInlet(): string | null {
    const p = this.inputPort;
    this.pin = p.pressure;
    this.tin = p.temperature;
    this.mfin = p.massflow;
    return p.fluid;
  }

  /** Without flow the element passes the inlet state on (at `pout`, normally the inlet pressure). */
  protected passThrough(fluid: string | null, pout: number): number {
    this.pout = pout;
    this.tout = this.tin;
    this.writeOutlet(fluid);
    return STEP_OK;
  }

  /**
   * alfa, the wall-to-gas coefficient at the Reynolds number the caller wrote into ALPHA_IO[0],
   * for this line's diameter and length and its gas state. Re comes in the array, not as an
   * argument: a call V8 does not inline boxes every double it passes.
   */
  protected updateAlfa(): void {
    const d = this.innerDiameter;
    const l = this.length;
    // the geometry can be set between steps
    if (!Object.is(d, this.lengthTermD) || !Object.is(l, this.lengthTermL)) {
      this.lengthTerm = lengthFactor(d, l);
      this.lengthTermD = d;
      this.lengthTermL = l;
      this.alfaRe = NaN;
    }
    // A function of Re and the gas's η and λ for a geometry: a mesh pass that brings the same
    // inlet again (about half of them in an OSK 3.7 burn) gets the same alfa, and OSK's line.
    const re = ALPHA_IO[0]!;
    const he = this.gas;
    if (Object.is(re, this.alfaRe) && Object.is(he.eta, this.alfaEta) && Object.is(he.lambda, this.alfaLambda)) {
      if (re > RE_MAX) this.ctx.log.info(RE_CLAMPED, this.name);
      this.alfa = this.alfaOf;
      return;
    }
    ALPHA_IO[1] = d;
    ALPHA_IO[2] = l;
    ALPHA_IO[3] = this.lengthTerm;
    gasWallAlphaStored(he, this.ctx.log, this.name, this.ctx.quirks);
    this.alfa = ALPHA_IO[0]!;
    this.alfaOf = this.alfa;
    this.alfaRe = re;
    this.alfaEta = he.eta;
    this.alfaLambda = he.lambda;
  }

  /**
   * The outlet port gets pout, tout and mfin. From the fields, not as arguments: a call V8 does
   * not inline (it skips sites that were rare when the caller was compiled) boxes every double.
   */
  protected writeOutlet(fluid: string | null): void {
    const out = this.outputPort;
    out.fluid = fluid;
    out.pressure = this.pout;
    out.temperature = this.tout;
    out.massflow = this.mfin;
  }

  override backIterStep(): number {
    const out = this.outputPort;
    const bad = rejectsBoundaryDemand(out, 'port 1', this.name, this.ctx.log);
    this.mfUpBackiter = out.boundaryMassflow;
    this.pUpBackiter = out.boundaryPressure;
    this.tUpBackiter = out.boundaryTemperature;
    demandMassflow(this.inputPort, out.boundaryFluid, this.mfUpBackiter);
    return bad ? STEP_ERROR : STEP_OK;
  }
}

/** Mass flows at or below this [kg/s] count as "no flow" (the element passes the state through). */
export const MIN_FLOW = 1e-6;
