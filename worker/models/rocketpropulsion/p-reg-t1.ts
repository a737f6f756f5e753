/**
 * PRegT1: dome pressure regulator (Java PRegT1; manual §11.6). Outlet pressure is a cubic in the inlet pressure
 * [bar]; the throttling heats helium by the Joule-Kelvin effect; the housing exchanges heat
 * with the gas like one pipe segment.
 */
import { defineModel, manipulatable, STEP_OK } from '../../kernel/model.js';
import { CP_HELIUM, updateHelium } from '../../physics/helium.js';
import { ALPHA_IO, heatToGas } from '../../physics/gas-heat-transfer.js';
import { JKC_IO, jouleKelvinStored } from '../../physics/helium-jkc.js';
import { GasLineElement, MIN_FLOW, UP_BACKITER_VARIABLES, GAS_LINE_PORTS, LINE_GEOMETRY_VARIABLES, lineStateVariables } from './gas-boundary.js';

/** The reference's value of π for the housing heat flow (`quirks.truncatedPi`). */
const PI_REG = 3.1415;

export class PRegT1 extends defineModel(
  {
    className: 'org.opensimkit.models.rocketpropulsion.PRegT1',
    solver: { name: 'Euler', maxStep: 10.0, minStep: 0.001 },
    lists: ['timeStep'],
    summary: 'Dome pressure regulator (outlet pressure polynomial in bar)',
    ports: GAS_LINE_PORTS,
    variables: {
      ...LINE_GEOMETRY_VARIABLES,
      mass: manipulatable.double('kg', 'Housing mass'),
      pcoeff: manipulatable.array(4, 'bar', 'Outlet pressure as a cubic in the inlet pressure [bar], coefficients c0..c3'),
      temperature: manipulatable.double('K', 'Housing temperature'),
      ...lineStateVariables('manipulatable'),
      ...UP_BACKITER_VARIABLES,
    },
  },
  GasLineElement,
) {
  qHFlow = 0;
  /** Gas temperature after throttling, before the housing heat. */
  tstatin = 0;
  /** OSK's info line when the gas warms by more than 10 K here: made once (in a burn it fires every iteration). */
  private readonly warmingMessage = `Temp. change > 10 deg. in press. regulator '${this.name}'`;

  override init(): void {
    this.qHFlow = 0.0;
  }


  /**
   * qHFlow: the housing-to-gas heat flow [W] at the gas temperature tstatin. From the fields, not
   * as an argument and a result: a call V8 does not inline boxes every double it passes.
   */
  private housingHeat(): void {
    const tGas = this.tstatin;
    if (!this.ctx.quirks.laminarNoHeatTransfer) this.qHFlow = heatToGas((this.alfa * Math.PI * this.innerDiameter * this.length) / 10, this.temperature, tGas, this.mfin);
    else this.qHFlow = (this.alfa * (this.ctx.quirks.truncatedPi ? PI_REG : Math.PI) * this.innerDiameter * this.length * (this.temperature - tGas)) / 10;
  }

  override timeStep(_time: number, dt: number): number {
    this.readInlet();
    if (this.mfin <= MIN_FLOW) return STEP_OK;
    this.housingHeat();
    this.tstatin = this.tstatin + this.qHFlow / (this.mfin * CP_HELIUM);
    this.temperature = this.temperature - (this.qHFlow * dt) / (this.mass * this.specificHeatCapacity);
    return STEP_OK;
  }

  override iterationStep(): number {
    const fluid = this.readInlet();
    const c = this.pcoeff;
    const open = !this.ctx.quirks.regulatorAboveInletPressure;
    if (this.mfin <= MIN_FLOW) {
      // OSK 3.7 behaviour, kept in both profiles: without flow the outlet shows only the constant term of the polynomial
      // (the lock-up pressure), under `corrected` no more than the inlet pressure.
      return this.passThrough(fluid, open ? Math.min(c[0]! * 1e5, this.pin) : c[0]! * 1e5);
    }
    const pinBar = this.pin / 1e5;
    JKC_IO[0] = pinBar;
    JKC_IO[1] = this.tin;
    jouleKelvinStored(this.ctx.log);
    const jkc = JKC_IO[0]!;
    // pow(p, 2), pow(p, 3): fdlibm's exact p·p, p·p·p (det-math.ts)
    const setBar = c[0]! + c[1]! * pinBar + c[2]! * (pinBar * pinBar) + c[3]! * (pinBar * pinBar * pinBar);
    // Below its set point a regulator is wide open: it passes the inlet pressure, it cannot raise it.
    const poutBar = open ? Math.min(setBar, pinBar) : setBar;
    this.pout = poutBar * 1e5;
    this.tout = this.tin + -jkc * (pinBar - poutBar);
    this.tstatin = this.tout;

    const d = this.innerDiameter;
    const he = this.gas;
    he.pPa = this.pout;
    he.tK = this.tout;
    updateHelium(he);
    const v = (this.mfin * 4) / (d * d * Math.PI * he.rho);
    ALPHA_IO[0] = (v * d) / he.nue;
    this.updateAlfa();
    this.housingHeat(); // at tstatin = tout
    const dT = this.qHFlow / (this.mfin * CP_HELIUM);
    this.tout = this.tout + dT;
    if (dT > 10.0) this.ctx.log.info(this.warmingMessage, this.name);
    this.writeOutlet(fluid);
    return STEP_OK;
  }
}
