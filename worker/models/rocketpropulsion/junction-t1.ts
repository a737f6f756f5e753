/**
 * JunctionT1: two helium inlets into one outlet (Java JunctionT1; manual §11.4). In the backward pass it splits
 * the downstream demand by `splitfactor`; in the forward pass it adjusts the split by a secant
 * step until the two inlet pressures agree within 1e5·epsrel Pa.
 */
import { defineModel, manipulatable, STEP_AGAIN, STEP_ERROR, STEP_OK } from '../../kernel/model.js';
import { demandMassflow, rejectsBoundaryDemand } from './gas-boundary.js';

/** Pressure mismatch scale [Pa]; the tolerance is this times epsrel. */
const PRESSURE_TOLERANCE_SCALE = 100000.0;

const M = manipulatable;

/** pin/tin/mfin + side: the state seen at one inlet. */
function inletState<S extends 'Left' | 'Right'>(side: S) {
  const where = `${side.toLowerCase()} inlet`;
  return {
    [`pin${side}`]: M.double('Pa', `Pressure at the ${where}`),
    [`tin${side}`]: M.double('K', `Temperature at the ${where}`),
    [`mfin${side}`]: M.double('kg/s', `Mass flow at the ${where}`),
  } as Record<`pin${S}` | `tin${S}` | `mfin${S}`, ReturnType<typeof M.double>>;
}

export class JunctionT1 extends defineModel({
  className: 'org.opensimkit.models.rocketpropulsion.JunctionT1',
  solver: { name: 'none', maxStep: 1.0e6, minStep: 1.0e-6 },
  lists: [],
  summary: 'Gas junction: two inlets, one outlet',
  ports: {
    inputPortLeft: { type: 'PureGasPort', direction: 'in', description: 'Left gas inlet' },
    inputPortRight: { type: 'PureGasPort', direction: 'in', description: 'Right gas inlet' },
    outputPort: { type: 'PureGasPort', direction: 'out', description: 'Gas outlet' },
  },
  variables: {
    ...inletState('Left'),
    ...inletState('Right'),
    pout: M.double('Pa', 'Outlet pressure (mean of the inlets)'),
    tout: M.double('K', 'Outlet temperature (flow-weighted mix)'),
    mfout: M.double('kg/s', 'Outlet mass flow'),
  },
}) {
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

    // OSK 3.7 behaviour, kept in both profiles: "no flow" is an exact comparison with 0.0.
    if (this.mfinLeft === 0.0 && this.mfinRight === 0.0) {
      this.emit(l.fluid, 0.0, (this.pinLeft + this.pinRight) / 2, (this.tinLeft + this.tinRight) / 2);
      return STEP_OK;
    }
    const checkValves = !this.ctx.quirks.junctionSplitUnbounded;
    if (this.mfinLeft === 0.0) {
      if (checkValves && this.splitfactor === 0 && this.pinLeft > this.pinRight + PRESSURE_TOLERANCE_SCALE * this.ctx.epsrel) return this.reopen(0.5);
      this.emit(r.fluid, this.mfinRight, this.pinRight, this.tinRight);
      return STEP_OK;
    }
    if (this.mfinRight === 0.0) {
      if (checkValves && this.splitfactor === 1 && this.pinRight > this.pinLeft + PRESSURE_TOLERANCE_SCALE * this.ctx.epsrel) return this.reopen(0.5);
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
        // A check valve per inlet: the lower one delivers nothing until the pressures meet.
        this.splitfactor = checkValves ? Math.min(1, Math.max(0, next)) : next;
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

  /** Both inlets at zero demand on one side while that side's pressure is higher: ask it to deliver again. */
  private reopen(splitfactor: number): number {
    this.oldsplitfactor = this.splitfactor;
    this.oldhydrError = this.pinLeft - this.pinRight;
    this.splitfactor = splitfactor;
    this.startflag = 1;
    return STEP_AGAIN;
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
