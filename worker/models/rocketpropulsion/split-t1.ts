/**
 * SplitT1: one helium inlet into two outlets (digest §2.7). The inflow is divided in the ratio
 * of the two downstream demands; pressure and temperature pass through.
 */
import { Model, STEP_ERROR, STEP_OK, type ModelDescriptor } from '../../kernel/model.js';
import type { FluidPort } from '../../kernel/ports.js';
import { UP_BACKITER_VARIABLES, rejectsBoundaryDemand, lineStateVariables } from './gas-boundary.js';

export class SplitT1 extends Model {
  static readonly descriptor: ModelDescriptor = {
    className: 'org.opensimkit.models.rocketpropulsion.SplitT1',
    type: 'SplitT1',
    solver: 'none',
    maxIntegStepSize: 1.0e6,
    minIntegStepSize: 1.0e-6,
    timeStep: false,
    regulStep: false,
    ports: {
      inputPort: { type: 'PureGasPort', direction: 'in' },
      outputPortLeft: { type: 'PureGasPort', direction: 'out' },
      outputPortRight: { type: 'PureGasPort', direction: 'out' },
    },
    variables: {
      ...lineStateVariables('manipulatable'),
      mfoutLeft: { type: 'double', access: 'manipulatable', unit: 'kg/s' },
      mfoutRight: { type: 'double', access: 'manipulatable', unit: 'kg/s' },
      ...UP_BACKITER_VARIABLES,
    },
    summary: 'Gas split: one inlet, two outlets',
  };

  pin = 0;
  tin = 0;
  mfin = 0;
  pout = 0;
  tout = 0;
  mfoutLeft = 0;
  mfoutRight = 0;
  pUpBackiter = 0;
  tUpBackiter = 0;
  mfUpBackiter = 0;
  inputPort!: FluidPort;
  outputPortLeft!: FluidPort;
  outputPortRight!: FluidPort;

  /** Downstream demands of the last backward pass [kg/s]. */
  mfboundLeft = 0;
  mfboundRight = 0;

  override iterationStep(): number {
    const p = this.inputPort;
    this.pin = p.pressure;
    this.tin = p.temperature;
    this.mfin = p.massflow;
    this.pout = this.pin;
    this.tout = this.tin;
    if (this.mfin > 0.0) {
      // OSK 3.7 quirk: both demands 0 with inflow gives NaN flows (0/0).
      const demand = this.mfboundLeft + this.mfboundRight;
      this.mfoutLeft = this.mfin * (this.mfboundLeft / demand);
      this.mfoutRight = this.mfin * (this.mfboundRight / demand);
    } else {
      this.mfoutLeft = 0.0;
      this.mfoutRight = 0.0;
    }
    this.outputPortLeft.setOutput(p.fluid, this.pout, this.tout, this.mfoutLeft);
    this.outputPortRight.setOutput(p.fluid, this.pout, this.tout, this.mfoutRight);
    return STEP_OK;
  }

  override backIterStep(): number {
    const l = this.outputPortLeft;
    const r = this.outputPortRight;
    const badLeft = rejectsBoundaryDemand(l, 'left port', this.name, this.ctx.log);
    const badRight = rejectsBoundaryDemand(r, 'right port', this.name, this.ctx.log);
    this.mfboundLeft = l.boundaryMassflow;
    this.mfboundRight = r.boundaryMassflow;
    this.mfUpBackiter = this.mfboundLeft + this.mfboundRight;
    this.pUpBackiter = (l.boundaryPressure + r.boundaryPressure) / 2;
    this.tUpBackiter = (l.boundaryTemperature + r.boundaryTemperature) / 2;
    this.inputPort.setBoundary(l.boundaryFluid, this.pUpBackiter, this.tUpBackiter, this.mfUpBackiter);
    return badLeft || badRight ? STEP_ERROR : STEP_OK;
  }
}
