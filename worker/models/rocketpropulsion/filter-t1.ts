/**
 * FilterT1: helium filter (Java FilterT1; manual §11.5). Pressure loss linear in the mass flow; heat exchange
 * with the housing, gas properties taken at mid-filter pressure.
 */
import { defineModel, manipulatable, STEP_OK } from '../../kernel/model.js';
import { CP_HELIUM, updateHelium } from '../../physics/helium.js';
import { ALPHA_IO, heatToGas } from '../../physics/gas-heat-transfer.js';
import { GasLineElement, MIN_FLOW, UP_BACKITER_VARIABLES, GAS_LINE_PORTS, LINE_GEOMETRY_VARIABLES, lineStateVariables } from './gas-boundary.js';

/**
 * OSK 3.7 behaviour, kept in both profiles: the time step divides the housing heat flow by 10 (as for one pipe segment),
 * the iteration does not, so heat given to the gas and heat taken from the housing differ.
 */
const HOUSING_HEAT_DIVISOR_TIMESTEP = 10;

export class FilterT1 extends defineModel(
  {
    className: 'org.opensimkit.models.rocketpropulsion.FilterT1',
    solver: { name: 'none', maxStep: 10.0, minStep: 0.001 },
    lists: ['timeStep'],
    summary: 'Helium filter with linear pressure loss',
    ports: GAS_LINE_PORTS,
    variables: {
      ...LINE_GEOMETRY_VARIABLES,
      specificMass: manipulatable.double('kg/m', 'Housing mass per length'),
      temperature: manipulatable.double('K', 'Housing temperature'),
      referencePressureLoss: manipulatable.double('Pa', 'Pressure loss at the reference mass flow', { xmlUnit: 'bar' }),
      referenceMassFlow: manipulatable.double('kg/s', 'Reference mass flow of the linear pressure loss'),
      ...lineStateVariables('readable'),
      ...UP_BACKITER_VARIABLES,
    },
  },
  GasLineElement,
) {
  qHFlow = 0;
  /** Housing mass [kg]. */
  mass = 0;
  /** OSK's info line when the gas warms by more than 10 K here: made once (in a burn it fires every iteration). */
  private readonly warmingMessage = `Temp. change > 10 deg. in filter '${this.name}`;

  override init(): void {
    this.qHFlow = 0.0;
    this.mass = this.specificMass * this.length;
    // OSK 3.7 behaviour, kept in both profiles: repeated init() multiplies the pressure loss by 1e5 again.
    this.referencePressureLoss = this.referencePressureLoss * 1e5;
  }


  /**
   * qHFlow: the housing-to-gas heat flow [W] at the inlet temperature. From the fields, not as an
   * argument and a result: a call V8 does not inline boxes every double it passes.
   */
  private housingHeat(): void {
    const tGas = this.tin;
    if (!this.ctx.quirks.laminarNoHeatTransfer) this.qHFlow = heatToGas(this.alfa * Math.PI * this.innerDiameter * this.length, this.temperature, tGas, this.mfin);
    else this.qHFlow = this.alfa * Math.PI * this.innerDiameter * this.length * (this.temperature - tGas);
  }

  override timeStep(_time: number, dt: number): number {
    this.readInlet();
    if (this.mfin <= MIN_FLOW) return STEP_OK;
    this.housingHeat();
    this.qHFlow = this.qHFlow / HOUSING_HEAT_DIVISOR_TIMESTEP;
    this.temperature = this.temperature - (this.qHFlow * dt) / (this.mass * this.specificHeatCapacity);
    return STEP_OK;
  }

  override iterationStep(): number {
    const fluid = this.readInlet();
    if (this.mfin <= MIN_FLOW) return this.passThrough(fluid, this.pin);
    const d = this.innerDiameter;
    const dp = (this.referencePressureLoss * this.mfin) / this.referenceMassFlow;
    const he = this.gas;
    he.pPa = this.pin - dp / 2;
    he.tK = this.tin;
    updateHelium(he);
    const v = (this.mfin * 4) / (d * d * Math.PI * he.rho);
    ALPHA_IO[0] = (v * d) / he.nue;
    this.updateAlfa();
    this.housingHeat();
    const dT = this.qHFlow / (this.mfin * CP_HELIUM);
    if (dT > 10.0) this.ctx.log.info(this.warmingMessage, this.name);
    this.pout = this.pin - dp;
    this.tout = this.tin + dT;
    this.writeOutlet(fluid);
    return STEP_OK;
  }
}
