/**
 * JunctionT1: two helium inlets into one outlet (digest §2.4). In the backward pass it splits
 * the downstream demand by `splitfactor`; in the forward pass it adjusts the split by a secant
 * step until the two inlet pressures agree within 1e5·epsrel Pa.
 */
import { Model, STEP_AGAIN, STEP_ERROR, STEP_OK, type ModelDescriptor } from '../../kernel/model.js';
import type { FluidPort } from '../../kernel/ports.js';
import { demandMassflow, rejectsBoundaryDemand } from './gas-boundary.js';

/** Pressure mismatch scale [Pa]; the tolerance is this times epsrel. */
const PRESSURE_TOLERANCE_SCALE = 100000.0;

export class JunctionT1 extends Model {
  static readonly descriptor: ModelDescriptor = {
    className: 'org.opensimkit.models.rocketpropulsion.JunctionT1',
    type: 'JunctionT1',
    solver: 'none',
    maxIntegStepSize: 1.0e6,
    minIntegStepSize: 1.0e-6,
    timeStep: false,
    regulStep: false,
    ports: {
      inputPortLeft: { type: 'PureGasPort', direction: 'in' },
      inputPortRight: { type: 'PureGasPort', direction: 'in' },
      outputPort: { type: 'PureGasPort', direction: 'out' },
    },
    variables: {
      pinLeft: { type: 'double', access: 'manipulatable', unit: 'Pa' },
      tinLeft: { type: 'double', access: 'manipulatable', unit: 'K' },
      mfinLeft: { type: 'double', access: 'manipulatable', unit: 'kg/s' },
      pinRight: { type: 'double', access: 'manipulatable', unit: 'Pa' },
      tinRight: { type: 'double', access: 'manipulatable', unit: 'K' },
      mfinRight: { type: 'double', access: 'manipulatable', unit: 'kg/s' },
      pout: { type: 'double', access: 'manipulatable', unit: 'Pa' },
      tout: { type: 'double', access: 'manipulatable', unit: 'K' },
      mfout: { type: 'double', access: 'manipulatable', unit: 'kg/s' },
    },
    summary: 'Gas junction: two inlets, one outlet',
  };

  pinLeft = 0;
  tinLeft = 0;
  mfinLeft = 0;
  pinRight = 0;
  tinRight = 0;
  mfinRight = 0;
  pout = 0;
  tout = 0;
  mfout = 0;
  inputPortLeft!: FluidPort;
  inputPortRight!: FluidPort;
  outputPort!: FluidPort;

  /** Share of the downstream demand asked from the left inlet. */
  splitfactor = 0;
  oldsplitfactor = 0;
  hydrError = 0;
  oldhydrError = 0;
  /** First change of the split factor. */
  stepsize = 0;
  startflag = 0;

  override init(): void {
    this.splitfactor = 0.5;
    this.oldsplitfactor = 0.5;
    this.stepsize = 0.1;
    this.startflag = 0;
  }

  override iterationStep(): number {
    const l = this.inputPortLeft;
    const r = this.inputPortRight;
    this.pinLeft = l.pressure;
    this.tinLeft = l.temperature;
    this.mfinLeft = l.massflow;
    this.pinRight = r.pressure;
    this.tinRight = r.temperature;
    this.mfinRight = r.massflow;

    // OSK 3.7 quirk: "no flow" is an exact comparison with 0.0.
    if (this.mfinLeft === 0.0 && this.mfinRight === 0.0) {
      this.emit(l.fluid, 0.0, (this.pinLeft + this.pinRight) / 2, (this.tinLeft + this.tinRight) / 2);
      return STEP_OK;
    }
    if (this.mfinLeft === 0.0) {
      this.emit(r.fluid, this.mfinRight, this.pinRight, this.tinRight);
      return STEP_OK;
    }
    if (this.mfinRight === 0.0) {
      this.emit(l.fluid, this.mfinLeft, this.pinLeft, this.tinLeft);
      return STEP_OK;
    }

    let result = STEP_OK;
    this.hydrError = this.pinLeft - this.pinRight;
    if (Math.abs(this.hydrError) >= PRESSURE_TOLERANCE_SCALE * this.ctx.epsrel) {
      if (this.startflag === 0) {
        this.splitfactor = this.oldsplitfactor + this.stepsize;
        this.oldhydrError = this.hydrError;
        this.startflag = 1;
      } else {
        const next =
          this.splitfactor +
          (this.hydrError * (this.splitfactor - this.oldsplitfactor)) / (this.oldhydrError - this.hydrError);
        this.oldhydrError = this.hydrError;
        this.oldsplitfactor = this.splitfactor;
        this.splitfactor = next;
      }
      result = STEP_AGAIN;
    } else {
      this.startflag = 1;
    }
    const mf = this.mfinLeft + this.mfinRight;
    const t = (this.tinLeft * this.mfinLeft + this.tinRight * this.mfinRight) / mf;
    this.emit(l.fluid, mf, (this.pinLeft + this.pinRight) / 2, t);
    return result;
  }

  private emit(fluid: string | null, mf: number, p: number, t: number): void {
    this.mfout = mf;
    this.pout = p;
    this.tout = t;
    this.outputPort.setOutput(fluid, p, t, mf);
  }

  override backIterStep(): number {
    const out = this.outputPort;
    const bad = rejectsBoundaryDemand(out, 'port 2', this.name, this.ctx.log);
    demandMassflow(this.inputPortLeft, out.boundaryFluid, out.boundaryMassflow * this.splitfactor);
    demandMassflow(this.inputPortRight, out.boundaryFluid, out.boundaryMassflow * (1.0 - this.splitfactor));
    return bad ? STEP_ERROR : STEP_OK;
  }
}
