/**
 * What EngineController and IntervalController share: two analog outputs, a control range,
 * a local clock in seconds, and a regulation step that (re)writes both outputs.
 */
import { Model, STEP_OK, type VariableSpec } from '../../kernel/model.js';
import type { AnalogPort } from '../../kernel/ports.js';

export const CONTROLLER_PORTS = {
  controlPort1: { type: 'AnalogPort', direction: 'out' },
  controlPort2: { type: 'AnalogPort', direction: 'out' },
} as const;

export const CONTROL_RANGE_VARIABLES: Readonly<Record<string, VariableSpec>> = {
  controlRangeMax: { type: 'double', access: 'manipulatable' },
  controlRangeMin: { type: 'double', access: 'manipulatable' },
};

export abstract class TwoChannelController extends Model {
  controlRangeMax = 0;
  controlRangeMin = 0;
  controlValue1 = 0;
  controlValue2 = 0;
  localtime = 0;
  controlPort1!: AnalogPort;
  controlPort2!: AnalogPort;

  /** New control values for the clock value just reached; called from the second time step on. */
  protected abstract updateControl(dt: number): void;

  override timeStep(_time: number, dt: number): number {
    // OSK 3.7 quirk: the first time step (localtime still 0) only starts the clock, so the
    // schedule lags one step and the ports keep what the regulation step wrote.
    const first = this.localtime === 0.0;
    this.localtime += dt;
    if (first) return STEP_OK;
    this.updateControl(dt);
    this.writePorts();
    return STEP_OK;
  }

  override regulStep(): number {
    this.writePorts();
    return STEP_OK;
  }

  private writePorts(): void {
    this.controlPort1.analogValue = this.controlValue1;
    this.controlPort2.analogValue = this.controlValue2;
  }
}
