/**
 * HPBottleT1: spherical helium high-pressure vessel (Java HPBottleT1; manual §11.2). Explicit Euler energy balance
 * of the gas with real-gas enthalpy, a stepped search for the real-gas pressure, and free
 * convection from the wall, whose heat reaches the gas one step late.
 */
import type { MassOnBoard } from '../../physics/model-links.js';
import { defineModel, manipulatable, readable, STEP_ERROR, STEP_OK } from '../../kernel/model.js';
import { CP_HELIUM, CV_HELIUM, R_HELIUM, compressibilityFactor, helium, heliumState, updateHelium } from '../../physics/helium.js';
import { JKC_IO, jouleKelvinStored } from '../../physics/helium-jkc.js';
import { rejectsBoundaryDemand } from './gas-boundary.js';
import * as det from '../../physics/det-math.js';

/** OSK's GLoad.load(): a constant 9.81 m/s². */
const G_LOAD = 9.81;
/** Reference pressure of the enthalpy polynomial [bar] (manual eq. 11.1). */
const ENTHALPY_REF_BAR = 5.0;
/** The reference's value of π for the sphere geometry (`quirks.truncatedPi`). */
const PI_BOTTLE = 3.14159;
/** Both profiles: init() sets this placeholder outflow, a start value the first backward pass replaces. */
const INIT_MASSFLOW = 0.01;

/** Specific enthalpy of helium [J/kg] at temperature T referred to 5 bar (manual eq. 11.1). */
function enthalpy(t: number): number {
  // pow(t, 2), pow(t, 3): fdlibm's exact t·t, t·t·t (det-math.ts)
  return -19846.5 + 5732.967 * t - 2.42982 * (t * t) + 3.332099e-3 * (t * t * t);
}

export class HPBottleT1 extends defineModel({
  className: 'org.opensimkit.models.rocketpropulsion.HPBottleT1',
  solver: { name: 'Euler', maxStep: 5.0, minStep: 0.001 },
  lists: ['timeStep'],
  summary: 'Helium high-pressure vessel (spherical)',
  ports: { outputPort: { type: 'PureGasPort', direction: 'out', description: 'Gas outlet' } },
  variables: {
    mass: manipulatable.double('kg', 'Mass of the vessel (wall)'),
    volume: manipulatable.double('m^3', 'Inner volume of the vessel'),
    specificHeatCapacity: manipulatable.double('J/(kg*K)', 'Specific heat capacity of the wall'),
    ptotal: manipulatable.double('Pa', 'Gas pressure', { xmlUnit: 'bar' }),
    ttotal: manipulatable.double('K', 'Gas temperature'),
    twall: manipulatable.double('K', 'Wall temperature (set to ttotal by init)'),
    pgrad: readable.double('Pa/s', 'Rate of change of the gas pressure'),
    tgrad: readable.double('K/s', 'Rate of change of the gas temperature'),
    twgrad: readable.double('K/s', 'Rate of change of the wall temperature'),
    mtotal: readable.double('kg', 'Gas mass in the vessel'),
    mftotal: readable.double('kg/s', 'Gas mass flow out of the vessel'),
    fluid: manipulatable.string('Gas in the vessel'),
  },
}) implements MassOnBoard {
  // Internal state, named as in the Java class.
  diam = 0;
  surface = 0;
  pold = 0;
  told = 0;
  twold = 0;
  /** Wall-to-gas heat flow of the previous step [W]. */
  qHFlow = 0;
  pinit = 0;

  private readonly gas = heliumState();

  override init(): void {
    // OSK 3.7 behaviour, kept in both profiles: repeated init() multiplies the pressure by 1e5 again.
    this.ptotal = this.ptotal * 1e5;
    const pi = this.ctx.quirks.truncatedPi ? PI_BOTTLE : Math.PI;
    const radius = det.pow((this.volume * 3) / (4 * pi), 0.33333);
    this.diam = radius * 2;
    this.surface = 4 * pi * det.pow(radius, 2);
    this.qHFlow = 0.0;
    this.pinit = this.ptotal;
    this.twall = this.ttotal;
    this.pgrad = 0;
    this.tgrad = 0;
    this.twgrad = 0;
    this.pold = this.ptotal;
    this.told = this.ttotal;
    this.twold = this.twall;
    this.mtotal = helium(this.ptotal, this.ttotal, this.gas).rho * this.volume;
    this.mftotal = INIT_MASSFLOW;
  }

  massOnBoard(): number {
    return this.mtotal;
  }

  override timeStep(_time: number, dt: number): number {
    const dm = this.mftotal * dt;
    const pBar = this.ptotal / 1e5;
    const t0 = this.ttotal;

    // Enthalpy of the gas, taken at the 5 bar reference state via the Joule-Kelvin coefficient.
    JKC_IO[0] = pBar;
    JKC_IO[1] = t0;
    jouleKelvinStored(this.ctx.log);
    const jkc = JKC_IO[0]!;
    const tRef = t0 + -jkc * (pBar - ENTHALPY_REF_BAR);
    const h = enthalpy(tRef);

    const m = this.mtotal;
    const dT =
      (this.qHFlow * dt) / (m * CV_HELIUM) + (this.mftotal * t0 * dt) / m - (h * this.mftotal * dt) / (m * CV_HELIUM);
    this.ttotal = t0 + dT;
    this.mtotal = m - dm;
    this.updateRealGasPressure();

    const he = this.gas;
    he.pPa = this.ptotal;
    he.tK = this.ttotal;
    updateHelium(he);
    const tw = this.twall;
    const t = this.ttotal;
    const prandtl = (CP_HELIUM * he.eta) / he.lambda;
    const dia = this.diam;
    const grashof = Math.abs(G_LOAD * (dia * dia * dia) * (tw - t)) / (he.nue * he.nue * ((tw + t) / 2));
    const nusselt = 0.098 * det.pow(grashof * prandtl, 0.345);
    const alpha = (nusselt * he.lambda) / this.diam;
    const qNew = alpha * this.surface * (tw - t);

    // OSK 3.7 behaviour, kept in both profiles: the wall loses the previous step's heat flow (one-step lag).
    this.twall = tw - (this.qHFlow * dt) / (this.mass * this.specificHeatCapacity);
    this.qHFlow = qNew;

    this.pgrad = (this.ptotal - this.pold) / dt;
    this.tgrad = (this.ttotal - this.told) / dt;
    this.twgrad = (this.twall - this.twold) / dt;
    this.pold = this.ptotal;
    this.told = this.ttotal;
    this.twold = this.twall;
    return STEP_OK;
  }

  /**
   * ptotal from the gas mass and temperature: p with p = Z(p)·ρ·R·T by a stepped search: steps of 1 MPa upwards from 0.7·ρRT,
   * stepping back and dividing the step by 10 whenever the guess overshoots, until the relative
   * residual is at most 1% of epsrel. OSK 3.7 behaviour, kept in both profiles: if the search reaches its upper end
   * (1.1·pinit) it takes the last value computed, converged or not (0 if none).
   */
  private updateRealGasPressure(): void {
    // From the fields, not arguments: no double crosses a call V8 may not inline (each would be boxed).
    const rho = this.mtotal / this.volume;
    const t = this.ttotal;
    const faktor = compressibilityFactor(t);
    const tol = 0.01 * this.ctx.epsrel;
    let lo = 0.7 * rho * R_HELIUM * t;
    let hi = this.pinit * 1.1;
    let step = 1e6;
    let p = 0;
    for (let guess = lo; guess < hi; guess += step) {
      const z = 1.0 + (faktor * guess) / 1e5;
      p = z * rho * R_HELIUM * t;
      if (Math.abs((guess - p) / guess) <= tol) break;
      if (guess > p) {
        lo = guess - step;
        hi = guess;
        step = step / 10;
        guess = lo;
      }
    }
    this.ptotal = p;
  }

  override iterationStep(): number {
    this.outputPort.setOutput(this.fluid, this.ptotal, this.ttotal, this.mftotal);
    return STEP_OK;
  }

  override backIterStep(): number {
    this.mftotal = this.outputPort.boundaryMassflow;
    return rejectsBoundaryDemand(this.outputPort, 'port 0', this.name, this.ctx.log) ? STEP_ERROR : STEP_OK;
  }
}
