/**
 * The manual's user-model example (section 16): a sensor put into a gas line that passes the
 * gas through unchanged and reports its temperature.
 */
import { Model, STEP_ERROR, STEP_OK, type ModelDescriptor } from '../../kernel/model.js';
import type { FluidPort } from '../../kernel/ports.js';
import { GAS_LINE_PORTS, rejectsBoundaryDemand } from '../rocketpropulsion/gas-boundary.js';

export class TemperatureSensor extends Model {
  static readonly descriptor: ModelDescriptor = {
    className: 'org.opensimkit.models.TemperatureSensor',
    type: 'TemperatureSensor',
    solver: 'none',
    maxIntegStepSize: 10.0,
    minIntegStepSize: 0.001,
    timeStep: true,
    regulStep: false,
    summary: 'Passes gas through and measures its temperature.',
    ports: GAS_LINE_PORTS,
    variables: {
      temperature: { type: 'double', access: 'readable', unit: 'K' },
    },
  };

  temperature = 0;
  inputPort!: FluidPort;
  outputPort!: FluidPort;

  /** The downstream demand goes upstream unchanged: the sensor takes no gas. */
  override backIterStep(): number {
    const out = this.outputPort;
    if (rejectsBoundaryDemand(out, 'port 1', this.name, this.ctx.log)) return STEP_ERROR;
    this.inputPort.setBoundary(out.boundaryFluid, out.boundaryPressure, out.boundaryTemperature, out.boundaryMassflow);
    return STEP_OK;
  }

  override iterationStep(): number {
    const inp = this.inputPort;
    this.temperature = inp.temperature;
    this.outputPort.setOutput(inp.fluid, inp.pressure, inp.temperature, inp.massflow);
    return STEP_OK;
  }
}
