/**
 * Backward-pass (boundary demand) handling shared by the helium-side models (digest §1.4): a
 * downstream model asks for a mass flow and marks pressure/temperature as "no demand".
 */
import { Model, NO_BOUNDARY, STEP_ERROR, STEP_OK, type Access, type ModelDescriptor, type VariableSpec } from '../../kernel/model.js';
import type { FluidPort } from '../../kernel/ports.js';
import type { SimLog } from '../../kernel/log.js';
import { heliumState } from '../../physics/helium.js';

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
export const GAS_LINE_PORTS: ModelDescriptor['ports'] = {
  inputPort: { type: 'PureGasPort', direction: 'in' },
  outputPort: { type: 'PureGasPort', direction: 'out' },
};

/** Geometry and wall heat capacity every gas line element has. */
export const LINE_GEOMETRY_VARIABLES: Readonly<Record<string, VariableSpec>> = {
  innerDiameter: { type: 'double', access: 'manipulatable', unit: 'm' },
  length: { type: 'double', access: 'manipulatable', unit: 'm' },
  specificHeatCapacity: { type: 'double', access: 'manipulatable', unit: 'J/(kg*K)' },
};

/** Inlet and outlet state copies; OSK annotates them differently per class. */
export function lineStateVariables(access: Access): Record<string, VariableSpec> {
  return {
    pin: { type: 'double', access, unit: 'Pa' },
    tin: { type: 'double', access, unit: 'K' },
    mfin: { type: 'double', access, unit: 'kg/s' },
    pout: { type: 'double', access, unit: 'Pa' },
    tout: { type: 'double', access, unit: 'K' },
  };
}

export const UP_BACKITER_VARIABLES: Readonly<Record<string, VariableSpec>> = {
  pUpBackiter: { type: 'double', access: 'manipulatable', unit: 'Pa' },
  tUpBackiter: { type: 'double', access: 'manipulatable', unit: 'K' },
  mfUpBackiter: { type: 'double', access: 'manipulatable', unit: 'kg/s' },
};

/** A one-in, one-out gas element (pipe, filter, regulator): the downstream demand goes straight up. */
export abstract class GasLineElement extends Model {
  inputPort!: FluidPort;
  outputPort!: FluidPort;
  innerDiameter = 0;
  length = 0;
  specificHeatCapacity = 0;
  pin = 0;
  tin = 0;
  mfin = 0;
  pout = 0;
  tout = 0;
  /** Wall-to-gas heat transfer coefficient of the last iteration [W/(m²·K)]. */
  alfa = 0;
  /** Helium properties of the last evaluation, reused to avoid allocation. */
  protected readonly gas = heliumState();
  pUpBackiter = 0;
  tUpBackiter = 0;
  mfUpBackiter = 0;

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
    this.outputPort.setOutput(fluid, this.pout, this.tout, this.mfin);
    return STEP_OK;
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
