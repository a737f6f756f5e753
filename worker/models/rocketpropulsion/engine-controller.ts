/**
 * EngineController: ramps both valve commands down linearly from controlRangeMax to
 * controlRangeMin, keeping their ratio (digest §2.10).
 */
import type { ModelDescriptor } from '../../kernel/model.js';
import { CONTROLLER_PORTS, CONTROL_RANGE_VARIABLES, TwoChannelController } from './two-channel-controller.js';

// OSK 3.7 quirk: the ramp is 0.001 per 0.5 s (1.0 → 0 in 500 s; the manual says 200 s).
const RAMP_DECREMENT = 0.001;
const RAMP_PERIOD = 0.5;

export class EngineController extends TwoChannelController {
  static readonly descriptor: ModelDescriptor = {
    className: 'org.opensimkit.models.rocketpropulsion.EngineController',
    type: 'EngineController',
    solver: 'none',
    maxIntegStepSize: 10.0,
    minIntegStepSize: 0.001,
    timeStep: true,
    regulStep: true,
    ports: CONTROLLER_PORTS,
    variables: {
      ...CONTROL_RANGE_VARIABLES,
      controlValue1Nom: { type: 'double', access: 'manipulatable' },
      controlValue2Nom: { type: 'double', access: 'manipulatable' },
      controlValueActual: { type: 'double', access: 'readable' },
      controlValue1: { type: 'double', access: 'readable' },
      controlValue2: { type: 'double', access: 'readable' },
      localtime: { type: 'double', access: 'readable', unit: 's' },
    },
    summary: 'Engine controller (linear ramp-down of both valve commands)',
  };

  controlValue1Nom = 0;
  controlValue2Nom = 0;
  controlValueActual = 0;

  override init(): void {
    this.localtime = 0.0;
    this.controlValueActual = this.controlRangeMax;
    this.setChannels();
  }

  protected override updateControl(dt: number): void {
    this.controlValueActual = this.controlValueActual - (RAMP_DECREMENT * dt) / RAMP_PERIOD;
    if (this.controlValueActual < this.controlRangeMin) this.controlValueActual = this.controlRangeMin;
    this.setChannels();
  }

  private setChannels(): void {
    this.controlValue1 = this.controlValueActual * this.controlValue1Nom;
    this.controlValue2 = this.controlValueActual * this.controlValue2Nom;
  }
}
