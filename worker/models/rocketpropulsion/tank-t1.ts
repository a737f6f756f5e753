/**
 * TankT1: combined oxidizer/fuel tank with a separation wall (Java TankT1; manual §11.8).
 *
 * Each compartment holds a liquid and a gas phase (helium, plus N2O4 vapour of constant mass on
 * the oxidizer side) and four wall pieces (outer / separation wall, in gas / liquid contact). The
 * 20 states YK are integrated with OSK's DEqSys over each time step; the tank pressures are imposed
 * by the pressurant inlets, and the tank answers with the helium flow it needs.
 *
 * The layout of YK is OSK's (kept for `get YK` and the traces); OX and FU below name its slots.
 * Heat flows count positive from wall (or liquid) to fluid. Names of internal fields are OSK's
 * (FORTRAN heritage: AW outer wall, TW separation wall, G/L gas/liquid, O/B oxidizer/fuel).
 */
import type { MassOnBoard } from '../../physics/model-links.js';
import { defineModel, manipulatable, readable, NO_BOUNDARY, STEP_ERROR, STEP_OK, STEP_AGAIN } from '../../kernel/model.js';
import type { FluidPort } from '../../kernel/ports.js';
import { DEqSys, DEQ_TOLERANCE_TOO_SMALL } from '../../physics/deqsys.js';
import { heliumState, updateHelium, CP_HELIUM, CV_HELIUM, R_HELIUM } from '../../physics/helium.js';
import { IO as JAVA_POW_IO, javaPowIntStored, javaPowSeriesStored, javaPowersStored } from '../../physics/java-pow.js';
import * as det from '../../physics/det-math.js';

/** Specific gas constant of N2O4 vapour [J/(kg·K)]. */
const R_OX_VAPOUR = 90.372;
/** Molar masses of helium and N2O4 [kg/mol]. */
const M_HELIUM = 4.003e-3;
const M_OXIDIZER = 92.011e-3;
// OSK writes Math.pow(M, .5), which is the square root in Java and in V8.
const SQRT_M_HELIUM = Math.sqrt(M_HELIUM);
const SQRT_M_OXIDIZER = Math.sqrt(M_OXIDIZER);
/** Liquid oxidizer density ρ = C + D·T + E·T² [kg/m³]. */
const RHO_OX_D = -1.979;
const RHO_OX_E = -4.826e-4;
/** Liquid fuel density ρ = CB + DB·T [kg/m³]. */
const RHO_FU_D = -0.93949;
/** OSK's GLoad.load(): a constant 9.81 m/s². */
const G_LOAD = 9.81;
const MMHG_TO_PA = 133.332;
/** Number of states and of polynomial coefficients. */
const N_STATES = 20;
const N_COEFF = 8;

/** Where one compartment's states sit in YK. */
interface StateSlots {
  /** Helium mass in the gas space [kg]. */
  readonly heMass: number;
  /** Gas temperature [K]. */
  readonly gasT: number;
  /** Gas volume [m³]. */
  readonly gasV: number;
  /** Compartment pressure [Pa] (imposed by the pressurant inlet: its rate is 0). */
  readonly p: number;
  /** Liquid temperature [K]. */
  readonly liqT: number;
  /** Wall temperatures [K]: outer wall and separation wall, each in gas or liquid contact. */
  readonly outerGasT: number;
  readonly outerLiqT: number;
  readonly sepGasT: number;
  readonly sepLiqT: number;
  /** Liquid mass [kg]. */
  readonly liqMass: number;
}

const OX: StateSlots = { heMass: 0, gasT: 1, gasV: 2, p: 3, liqT: 4, outerGasT: 5, outerLiqT: 6, sepGasT: 7, sepLiqT: 8, liqMass: 18 };
const FU: StateSlots = { p: 9, heMass: 10, gasT: 11, liqT: 12, gasV: 13, outerGasT: 14, outerLiqT: 15, sepGasT: 16, sepLiqT: 17, liqMass: 19 };

/** "heMass 0, gasT 1, …" for the YK description. */
function slotList(slots: StateSlots): string {
  return Object.entries(slots)
    .map(([name, index]) => `${name} ${index}`)
    .join(', ');
}

/**
 * What the derivative works out for one compartment before the rates (one preallocated object
 * per compartment, rewritten on every call).
 */
class CompartmentTerms {
  rhoLiq = 0;
  vLiq = 0;
  /** Liquid-wetted and gas-wetted outer / separation wall areas and the free surface [m²]. */
  outerLiqArea = 0;
  sepLiqArea = 0;
  freeSurface = 0;
  outerGasArea = 0;
  sepGasArea = 0;
  cpLiq = 0;
  /** Heat flows [W] into the fluids: outer/separation wall → gas or liquid, liquid → gas. */
  qOuterGas = 0;
  qOuterLiq = 0;
  qSepGas = 0;
  qSepLiq = 0;
  qLiqGas = 0;
  /** Wall masses in liquid contact [kg], and the gas-side wall mass rates [kg/s]. */
  mOuterLiq = 0;
  mSepLiq = 0;
  mdotOuterGas = 0;
  mdotSepGas = 0;
  /** Gas constant of the gas phase [J/(kg·K)] and its total heat capacity m·cv [J/K] (oxidizer side only). */
  rGas = 0;
  cvGasTotal = 0;
  /** What the free convection needs: the characteristic length [m], ν [m²/s], Pr and λ [W/(m·K)] of gas and liquid. */
  charLen = 0;
  nueGas = 0;
  prGas = 0;
  lamGas = 0;
  nueLiq = 0;
  prLiq = 0;
  lamLiq = 0;
  /** Wall specific heat [J/(kg·K)] and the gas-side wall masses [kg], for the wall rates. */
  wallCp = 0;
  mOuterGas = 0;
  mSepGas = 0;
  /**
   * Whether this derivative call works out the liquid's terms (rhoLiq … freeSurface, cpLiq,
   * nueLiq, prLiq, lamLiq: functions of its temperature and mass alone), or they hold from the
   * call before. Without outflow and heat (engine off) England's six stages share one liquid.
   */
  liquidNew = true;
  /** The liquid temperature and mass the liquid's terms were worked out for (NaN: none). */
  private liquidAtT = NaN;
  private liquidAtMass = NaN;
  /** charLen³ and the charLen it is of. */
  charLen3 = 0;
  charLen3Of = NaN;

  /** Sets liquidNew for the state y (its liquid temperature and mass). */
  checkLiquid(y: ArrayLike<number>, s: StateSlots): void {
    const liqT = y[s.liqT]!;
    const liqMass = y[s.liqMass]!;
    this.liquidNew = !(Object.is(liqT, this.liquidAtT) && Object.is(liqMass, this.liquidAtMass));
    this.liquidAtT = liqT;
    this.liquidAtMass = liqMass;
  }

  /** Once a step: the tank's coefficients may be set between steps. */
  forgetLiquid(): void {
    this.liquidAtT = NaN;
  }
}

/*
 * Scratch of the derivative. The hot path passes no doubles as arguments and returns none from
 * functions V8 does not inline: each of those would be a new heap number.
 */
/** Powers 0…7 of the liquid level. */
const LEVEL_POWERS = new Float64Array(8);
/** Powers 0…4 of the liquid temperature. */
const LIQUID_T_POWERS = new Float64Array(5);
/** The five convection surfaces: outer wall–gas, outer wall–liquid, separation wall–gas, separation wall–liquid, liquid–gas. */
const SURFACES = 5;
const SURFACE_IN_LIQUID = [false, true, false, true, false];
const SURFACE_AREA = new Float64Array(SURFACES);
const SURFACE_T = new Float64Array(SURFACES);
const FLUID_T = new Float64Array(SURFACES);

/**
 * The liquid-wetted areas at the level whose powers are in LEVEL_POWERS: the three polynomials
 * of OSK (Σ c[i]·level^i, each summed in index order) in one pass over the powers.
 */
function wettedAreas(t: CompartmentTerms, outer: number[], sep: number[], free: number[]): void {
  let outerSum = 0;
  let sepSum = 0;
  let freeSum = 0;
  for (let i = 0; i < N_COEFF; i++) {
    const p = LEVEL_POWERS[i]!;
    outerSum = outerSum + outer[i]! * p;
    sepSum = sepSum + sep[i]! * p;
    freeSum = freeSum + free[i]! * p;
  }
  t.outerLiqArea = outerSum;
  t.sepLiqArea = sepSum;
  t.freeSurface = freeSum;
}

/**
 * The five free-convection heat flows of a compartment (walls → gas and liquid, liquid → gas),
 * each from a surface at tw into a fluid at t [W]:
 * Gr = |g·L³·(tw − t) / (ν²·(tw + t)/2)|, Nu = c·(Gr·Pr)^exp, α = Nu·λ/L, Q = area·α·(tw − t).
 */
function heatFlows(t: CompartmentTerms, y: ArrayLike<number>, s: StateSlots): void {
  const tGas = y[s.gasT]!;
  const tLiq = y[s.liqT]!;
  const len = t.charLen;
  if (!Object.is(len, t.charLen3Of)) {
    JAVA_POW_IO[0] = len;
    javaPowIntStored(3);
    t.charLen3 = JAVA_POW_IO[0]!;
    t.charLen3Of = len;
  }
  const len3 = t.charLen3;
  const nueGas2 = t.nueGas * t.nueGas;
  const nueLiq2 = t.nueLiq * t.nueLiq;
  SURFACE_AREA[0] = t.outerGasArea;
  SURFACE_T[0] = y[s.outerGasT]!;
  FLUID_T[0] = tGas;
  SURFACE_AREA[1] = t.outerLiqArea;
  SURFACE_T[1] = y[s.outerLiqT]!;
  FLUID_T[1] = tLiq;
  SURFACE_AREA[2] = t.sepGasArea;
  SURFACE_T[2] = y[s.sepGasT]!;
  FLUID_T[2] = tGas;
  SURFACE_AREA[3] = t.sepLiqArea;
  SURFACE_T[3] = y[s.sepLiqT]!;
  FLUID_T[3] = tLiq;
  SURFACE_AREA[4] = t.freeSurface;
  SURFACE_T[4] = tLiq;
  FLUID_T[4] = tGas;
  for (let k = 0; k < SURFACES; k++) {
    const inLiquid = SURFACE_IN_LIQUID[k]!;
    const tw = SURFACE_T[k]!;
    const tf = FLUID_T[k]!;
    let gr = G_LOAD * len3 * (tw - tf);
    gr = gr / (((inLiquid ? nueLiq2 : nueGas2) * (tw + tf)) / 2);
    gr = Math.abs(gr);
    // pow's body through det-math's IO: inside the integrator V8 does not inline det.pow here, and the call boxes its doubles
    det.IO[0] = gr * (k === 4 || !inLiquid ? t.prGas : t.prLiq);
    det.powWithStored(k === 4 ? NU_LG_EXP : NU_WALL_EXP);
    const nu = (k === 4 ? NU_LG_C : NU_WALL_C) * det.IO[0]!;
    const alpha = (nu * (inLiquid ? t.lamLiq : t.lamGas)) / len;
    const q = SURFACE_AREA[k]! * alpha * (tw - tf);
    if (k === 0) t.qOuterGas = q;
    else if (k === 1) t.qOuterLiq = q;
    else if (k === 2) t.qSepGas = q;
    else if (k === 3) t.qSepLiq = q;
    else t.qLiqGas = q;
  }
}

/**
 * Temperature rates of a compartment's four wall pieces (t.wallCp: wall specific heat; t.mOuterGas,
 * t.mSepGas: the gas-side wall masses). A gas-side piece loses its heat flow and gains the warmer
 * wall that the sinking liquid uncovers (mass rate mdot at the liquid-side wall temperature).
 * OSK 3.7 behaviour, kept in both profiles: the wall specific heat is SPWKO/SPWKB, which the code
 * comments call propellant heat capacities; of the two liquid-side pieces only one is guarded
 * against zero mass (the fuel's outer wall, the oxidizer's separation wall); the other divides
 * by it.
 */
function wallRates(t: CompartmentTerms, y: ArrayLike<number>, f: Float64Array, s: StateSlots, guardOuter: boolean): void {
  const cw = t.wallCp;
  f[s.outerGasT] = (-t.qOuterGas + cw * (y[s.outerLiqT]! - y[s.outerGasT]!) * t.mdotOuterGas) / (t.mOuterGas * cw);
  f[s.outerLiqT] = guardOuter && !(t.mOuterLiq > 0) ? 0 : -t.qOuterLiq / (t.mOuterLiq * cw);
  f[s.sepGasT] = (-t.qSepGas + cw * (y[s.sepLiqT]! - y[s.sepGasT]!) * t.mdotSepGas) / (t.mSepGas * cw);
  f[s.sepLiqT] = !guardOuter && !(t.mSepLiq > 0) ? 0 : -t.qSepLiq / (t.mSepLiq * cw);
}

const heatIntoLiquid = (t: CompartmentTerms): number => t.qOuterLiq + t.qSepLiq - t.qLiqGas;
const heatIntoGas = (t: CompartmentTerms): number => t.qOuterGas + t.qSepGas + t.qLiqGas;

/**
 * Derivative calls DEqSys may make per time step. `quirks.tankIntegratorFourCalls`: 4, i.e. one
 * England step (6 calls) and at most one accepted sub-step after a rejection; else enough for
 * the step-size control to reach the tolerance (100 England steps).
 */
const OSK_IFMAX = 4;
const IFMAX = 600;
/**
 * `quirks.tankFirstWallRateFromZero`: the "previous" time starts at −0.5 s and the previous
 * gas-wall masses at 0, while the `X == 0` branch meant to initialise them never fires (X is
 * epoch seconds), so the first step's wall-mass rates are (M − 0)/(t + 0.5): tiny, but part of
 * the reference numbers. Otherwise the first step starts from the wall masses themselves (rate 0).
 */
const INITIAL_ZEITA = -0.5;
/**
 * The supply counts as closed when less than this fraction of the pressurant demand arrives, or
 * when its pressure is below the gas pressure by more than this margin (a regulated pressure
 * drifts by far less per step as the bottles empty).
 */
const SUPPLY_CLOSED_FRACTION = 0.01;
const SUPPLY_PRESSURE_MARGIN = 0.01;

/** Share of the initial liquid load a compartment cannot expel (the unusable residual, the heel). */
const RESIDUAL_FRACTION = 0.001;

/**
 * Oxidizer vapour pressure log10(p/mmHg) = A/T + B, coefficients by temperature range
 * (only evaluated at init).
 */
function oxVapourCoefficients(t: number): [number, number] {
  if (t < 233) return [-2881.007, 13.4];
  if (t < 263) return [-2373.331, 11.214];
  return [-1741.348, 8.814];
}

// Java's Math.pow(x, 2) is x·x (javaPowInt's n = 2), written so below.
function oxLiquidDensity(t: number): number {
  return 2066.0 + RHO_OX_D * t + RHO_OX_E * (t * t);
}

function fuLiquidDensity(t: number): number {
  return 1150.34 + RHO_FU_D * t;
}

/** Nusselt law for the walls (sphere, free convection) and for the liquid–gas interface. */
const NU_WALL_C = 0.098;
const NU_WALL_EXP = det.powExponents(0.345);
const NU_LG_C = 0.14;
const NU_LG_EXP = det.powExponents(0.333);

/**
 * OSK 3.7 behaviour, kept in both profiles: the pressurant demand is |Δm|/dt, so helium lost from the gas phase also
 * counts as demand.
 */
function pressurantDemand(previousMass: number, mass: number, dt: number): number {
  return Math.abs(previousMass - mass) / dt;
}

/**
 * OSK 3.7 behaviour, kept in both profiles: the relative flow error divides by the demand: 0/0 = NaN counts as converged,
 * x/0 = ∞ as not converged.
 */
function flowConverged(inflow: number, demand: number): boolean {
  return !(Math.abs((inflow - demand) / demand) > 0.02);
}

const M = manipulatable;

export class TankT1 extends defineModel({
  className: 'org.opensimkit.models.rocketpropulsion.TankT1',
  solver: { name: 'RKF-4/5', maxStep: 5.0, minStep: 0.001 },
  lists: ['timeStep'],
  summary: 'Fuel/oxidizer tank with separation wall, 20-state DEQ system',
  ports: {
    inputPortFuelPressureGas: { type: 'PureGasPort', direction: 'in', description: 'Pressurant gas into the fuel compartment' },
    inputPortOxidizerPressureGas: { type: 'PureGasPort', direction: 'in', description: 'Pressurant gas into the oxidizer compartment' },
    outputPortFuel: { type: 'PureLiquidPort', direction: 'out', description: 'Liquid fuel outlet' },
    outputPortOxidizer: { type: 'PureLiquidPort', direction: 'out', description: 'Liquid oxidizer outlet' },
  },
  variables: {
    fuel: M.string('Fuel name, passed to the fuel outlet'),
    oxidizer: M.string('Oxidizer name, passed to the oxidizer outlet'),
    fuPressGas: M.string('Pressurant gas of the fuel compartment'),
    oxPressGas: M.string('Pressurant gas of the oxidizer compartment'),
    pinFPG: M.double('Pa', 'Fuel-side pressurant inlet pressure'),
    tinFPG: M.double('K', 'Fuel-side pressurant inlet temperature'),
    mfinFPG: M.double('kg/s', 'Fuel-side pressurant inflow'),
    pinOPG: M.double('Pa', 'Oxidizer-side pressurant inlet pressure'),
    tinOPG: M.double('K', 'Oxidizer-side pressurant inlet temperature'),
    mfinOPG: M.double('kg/s', 'Oxidizer-side pressurant inflow'),
    poutFuel: M.double('Pa', 'Fuel outlet pressure'),
    toutFuel: M.double('K', 'Fuel outlet temperature'),
    mfoutFuel: M.double('kg/s', 'Fuel outflow'),
    poutOxidizer: M.double('Pa', 'Oxidizer outlet pressure'),
    toutOxidizer: M.double('K', 'Oxidizer outlet temperature'),
    mfoutOxidizer: M.double('kg/s', 'Oxidizer outflow'),
    VTBR: M.double('m^3', 'Volume of the fuel compartment'),
    VTOX: M.double('m^3', 'Volume of the oxidizer compartment'),
    FAWO: M.double('m^2', 'Outer wall area of the oxidizer compartment'),
    FTWO: M.double('m^2', 'Separation wall area on the oxidizer side'),
    FAWB: M.double('m^2', 'Outer wall area of the fuel compartment'),
    FTWB: M.double('m^2', 'Separation wall area on the fuel side'),
    HGOX: M.double('m', 'Oxidizer fill level where the surface polynomials switch to the *2 set'),
    HGBR: M.double('m', 'Fuel fill level where the surface polynomials switch to the *2 set'),
    CHARMO: M.double('m', 'Characteristic length (diameter) of the oxidizer compartment'),
    CHARMB: M.double('m', 'Characteristic length (diameter) of the fuel compartment'),
    FMAWO: M.double('kg/m^2', 'Area-specific mass of the oxidizer outer wall'),
    FMTW: M.double('kg/m^2', 'Area-specific mass of the separation wall'),
    FMAWB: M.double('kg/m^2', 'Area-specific mass of the fuel outer wall'),
    SPWKO: M.double('J/(kg*K)', 'Specific heat capacity of the oxidizer-side walls'),
    SPWKB: M.double('J/(kg*K)', 'Specific heat capacity of the fuel-side walls'),
    PTO: M.double('Pa', 'Nominal oxidizer compartment pressure', { xmlUnit: 'bar' }),
    PENDOX: M.double('Pa', 'Oxidizer pressure at blowdown end (unused)', { xmlUnit: 'bar' }),
    PTB: M.double('Pa', 'Nominal fuel compartment pressure', { xmlUnit: 'bar' }),
    PENDBR: M.double('Pa', 'Fuel pressure at blowdown end (unused)', { xmlUnit: 'bar' }),
    VANFOX: M.double('m^3', 'Initial liquid oxidizer volume'),
    TANFOX: M.double('K', 'Initial oxidizer temperature'),
    VANFBR: M.double('m^3', 'Initial liquid fuel volume'),
    TANFBR: M.double('K', 'Initial fuel temperature'),
    fuLevel: M.array(N_COEFF, 'm', 'Fuel fill level vs liquid volume [m^3], polynomial coefficients'),
    fuCOutWSfc: M.array(N_COEFF, 'm^2', 'Fuel-wetted outer wall area vs level, above HGBR'),
    fuCSepWSfc: M.array(N_COEFF, 'm^2', 'Fuel-wetted separation wall area vs level, above HGBR'),
    fuSfc: M.array(N_COEFF, 'm^2', 'Free liquid fuel surface vs level, above HGBR'),
    fuCOutWSfc2: M.array(N_COEFF, 'm^2', 'Fuel-wetted outer wall area vs level, at or below HGBR'),
    fuCSepWSfc2: M.array(N_COEFF, 'm^2', 'Fuel-wetted separation wall area vs level, at or below HGBR'),
    fuSfc2: M.array(N_COEFF, 'm^2', 'Free liquid fuel surface vs level, at or below HGBR'),
    oxLevel: M.array(N_COEFF, 'm', 'Oxidizer fill level vs liquid volume [m^3], polynomial coefficients'),
    oxCOutWSfc: M.array(N_COEFF, 'm^2', 'Oxidizer-wetted outer wall area vs level, above HGOX'),
    oxCSepWSfc: M.array(N_COEFF, 'm^2', 'Oxidizer-wetted separation wall area vs level, above HGOX'),
    oxSfc: M.array(N_COEFF, 'm^2', 'Free liquid oxidizer surface vs level, above HGOX'),
    oxCOutWSfc2: M.array(N_COEFF, 'm^2', 'Oxidizer-wetted outer wall area vs level, at or below HGOX'),
    oxCSepWSfc2: M.array(N_COEFF, 'm^2', 'Oxidizer-wetted separation wall area vs level, at or below HGOX'),
    oxSfc2: M.array(N_COEFF, 'm^2', 'Free liquid oxidizer surface vs level, at or below HGOX'),
    YK: M.array(N_STATES, '', `DEQ state vector (kg, K, m^3, Pa), oxidizer ${slotList(OX)}; fuel ${slotList(FU)}`),
    poxt: readable.double('bar', 'Oxidizer compartment pressure'),
    tGOxT: readable.double('K', 'Oxidizer-side gas temperature'),
    tLOxT: readable.double('K', 'Liquid oxidizer temperature'),
    PFuT: readable.double('bar', 'Fuel compartment pressure'),
    tGFuT: readable.double('K', 'Fuel-side gas temperature'),
    tLFuT: readable.double('K', 'Liquid fuel temperature'),
  },
}) implements MassOnBoard {
  // Internal state, named as in OSK (and in the reference traces).
  mfBoundFuelPress = 0;
  mfBoundOxPress = 0;
  pBoundFuelPress = 0;
  pBoundOxPress = 0;
  mfBoundFuel = 0;
  mfBoundOx = 0;
  /** Oxidizer vapour pressure at init [Pa] and its coefficients. */
  PVO = 0;
  AO = 0;
  BO = 0;
  /** Pressurant inlet temperatures. */
  THEINO = 0;
  THEINB = 0;
  /** Gas-side wall masses as left by the last derivative call, and at the previous time step. */
  MAWGO = 0;
  MTWGO = 0;
  MAWGB = 0;
  MTWGB = 0;
  MAWGOA = 0;
  MTWGOA = 0;
  MAWGBA = 0;
  MTWGBA = 0;
  /** Pressurant demand [kg/s]. */
  MPHEOX = 0;
  MPHEBR = 0;
  /** Time of the previous time step [s]. */
  ZEITA = 0;
  /** Initial liquid masses. */
  MLOX = 0;
  MLBR = 0;
  /** Liquid outflows at the last time step (kept for inspection only, as in OSK). */
  MPKTLO = 0;
  MPKTLB = 0;
  /** Oxidizer vapour mass in the gas phase, constant after init (manual eq. 11.22). */
  MDO = 0;
  /** Helium masses at the previous time step. */
  MHEOXA = 0;
  MHEBRA = 0;
  IFMAX = 0;
  /** Passed by value to DEqSys in OSK 3.7, so they stay 0 (kept: diagnostics only). */
  IFANZ = 0;
  IFEHL = 0;
  /**
   * Blowdown flag (manual §11.8.4): 1 while either compartment runs as a closed gas volume.
   * OSK 3.7 never sets it (`quirks.tankBlowdownNeverEnabled`; PENDOX/PENDBR are unused).
   */
  BDFLAG = 0;
  /** Per compartment: the pressurant supply is closed, so the gas expands on its own. */
  private blowdownOx = false;
  private blowdownFu = false;
  /** False until the first time step has set the previous wall masses (see INITIAL_ZEITA). */
  private wallMassesKnown = true;

  private readonly integrator = new DEqSys(N_STATES, this.ctx.log, this.name, this.ctx.quirks.normIgnoresNegative);
  private readonly derivatives = (x: number, y: ArrayLike<number>, f: Float64Array): void => this.deqDeriv(x, y, f);
  private readonly heOx = heliumState();
  private readonly heFu = heliumState();
  private readonly oxTerms = new CompartmentTerms();
  private readonly fuTerms = new CompartmentTerms();

  override init(): void {
    const y = this.YK;
    // OSK multiplies on every init, so `call init` scales the pressures again.
    this.PTB = this.PTB * 1e5;
    this.PENDBR = this.PENDBR * 1e5;
    this.PTO = this.PTO * 1e5;
    this.PENDOX = this.PENDOX * 1e5;
    y[OX.p] = this.PTO;
    y[FU.p] = this.PTB;
    this.pBoundFuelPress = this.PTB;
    this.pBoundOxPress = this.PTO;
    this.BDFLAG = 0;
    this.blowdownOx = false;
    this.blowdownFu = false;

    const tox = this.TANFOX;
    const tfu = this.TANFBR;
    this.MLOX = this.VANFOX * oxLiquidDensity(tox);
    this.MLBR = this.VANFBR * fuLiquidDensity(tfu);
    y[OX.liqMass] = this.MLOX;
    y[FU.liqMass] = this.MLBR;

    y[OX.gasV] = this.VTOX - this.VANFOX;
    for (const slot of [OX.liqT, OX.outerGasT, OX.outerLiqT, OX.sepGasT, OX.sepLiqT, OX.gasT]) y[slot] = tox;
    [this.AO, this.BO] = oxVapourCoefficients(tox);
    this.PVO = det.pow(10, this.AO / tox + this.BO) * MMHG_TO_PA;
    this.MDO = (this.PVO * y[OX.gasV]) / (tox * R_OX_VAPOUR);
    y[OX.heMass] = ((y[OX.p] - this.PVO) * y[OX.gasV]) / (tox * R_HELIUM);
    this.MHEOXA = y[OX.heMass];

    y[FU.gasV] = this.VTBR - this.VANFBR;
    y[FU.heMass] = (y[FU.p] * y[FU.gasV]) / (R_HELIUM * tfu);
    this.MHEBRA = y[FU.heMass];
    for (const slot of [FU.gasT, FU.liqT, FU.outerGasT, FU.outerLiqT, FU.sepGasT, FU.sepLiqT]) y[slot] = tfu;

    this.MPHEOX = 0;
    this.MPHEBR = 0;
    this.mfBoundFuelPress = 0;
    this.mfBoundOxPress = 0;
    this.IFMAX = this.ctx.quirks.tankIntegratorFourCalls ? OSK_IFMAX : IFMAX;
    this.ZEITA = INITIAL_ZEITA;
    this.wallMassesKnown = this.ctx.quirks.tankFirstWallRateFromZero;
  }

  /** Helium in both gas spaces, both liquids and the oxidizer vapour. */
  massOnBoard(): number {
    const y = this.YK;
    return y[OX.heMass]! + y[FU.heMass]! + y[OX.liqMass]! + y[FU.liqMass]! + this.MDO;
  }

  override timeStep(time: number, dt: number): number {
    const y = this.YK;
    this.MPKTLB = this.mfBoundFuel;
    this.MPKTLO = this.mfBoundOx;
    // Pressurized mode: the pressures are imposed by the regulator chain, overwritten every step
    // (their derivatives are 0). In blowdown mode they are integrated.
    if (!this.ctx.quirks.tankBlowdownNeverEnabled) this.updateBlowdown();
    if (!this.blowdownFu) y[FU.p] = this.inputPortFuelPressureGas.pressure;
    if (!this.blowdownOx) y[OX.p] = this.inputPortOxidizerPressureGas.pressure;
    this.THEINB = this.inputPortFuelPressureGas.temperature;
    this.THEINO = this.inputPortOxidizerPressureGas.temperature;
    this.oxTerms.forgetLiquid();
    this.fuTerms.forgetLiquid();

    // OSK 3.7 behaviour, kept in both profiles: only code 1 counts as an error; 2–4 (nothing integrated) and 5 (partial
    // integration after a rejected step) pass silently.
    const code = this.integrator.integrate(
      this.derivatives,
      time,
      y,
      time + dt,
      dt,
      this.ctx.epsabs,
      this.ctx.epsrel,
      this.IFMAX,
    );
    const failed = code === DEQ_TOLERANCE_TOO_SMALL;
    if (failed) this.ctx.log.info(`Error in timestep integration of component '${this.name}'`, this.name);

    this.ZEITA = time;
    this.wallMassesKnown = true;
    // The "previous" wall masses are those of the last derivative call (England's 6th stage).
    this.MAWGOA = this.MAWGO;
    this.MTWGOA = this.MTWGO;
    this.MAWGBA = this.MAWGB;
    this.MTWGBA = this.MTWGB;
    this.MPHEBR = pressurantDemand(this.MHEBRA, y[FU.heMass]!, dt);
    this.MPHEOX = pressurantDemand(this.MHEOXA, y[OX.heMass]!, dt);
    this.MHEBRA = y[FU.heMass]!;
    this.MHEOXA = y[OX.heMass]!;
    this.mfBoundFuelPress = this.MPHEBR;
    this.mfBoundOxPress = this.MPHEOX;
    this.pBoundFuelPress = y[FU.p]!;
    this.pBoundOxPress = y[OX.p]!;
    return failed ? STEP_ERROR : STEP_OK;
  }

  /**
   * A compartment enters blowdown when its supply closes: the supply pressure is clearly below
   * the gas pressure (gas cannot flow back), or the tank asked for pressurant and (almost)
   * nothing arrived (a closed valve, an exhausted bottle). As in the manual (§11.8.4: the stage
   * then runs until the tank pressure has fallen to the minimum for engine feed) it is the last
   * phase: the compartment stays in blowdown, so no step books helium that never flowed.
   */
  private updateBlowdown(): void {
    const y = this.YK;
    const closed = (p: FluidPort, gasPressure: number, demand: number) =>
      p.pressure < (1 - SUPPLY_PRESSURE_MARGIN) * gasPressure || (demand > 0 && p.massflow <= SUPPLY_CLOSED_FRACTION * demand);
    this.blowdownOx ||= closed(this.inputPortOxidizerPressureGas, y[OX.p]!, this.mfBoundOxPress);
    this.blowdownFu ||= closed(this.inputPortFuelPressureGas, y[FU.p]!, this.mfBoundFuelPress);
    this.BDFLAG = this.blowdownOx || this.blowdownFu ? 1 : 0;
  }

  override iterationStep(): number {
    const fuIn = this.inputPortFuelPressureGas;
    const oxIn = this.inputPortOxidizerPressureGas;
    const y = this.YK;
    this.pinFPG = fuIn.pressure;
    this.tinFPG = fuIn.temperature;
    this.mfinFPG = fuIn.massflow;
    this.pinOPG = oxIn.pressure;
    this.tinOPG = oxIn.temperature;
    this.mfinOPG = oxIn.massflow;
    const converged =
      flowConverged(this.mfinFPG, this.mfBoundFuelPress) && flowConverged(this.mfinOPG, this.mfBoundOxPress);

    this.mfoutFuel = this.mfBoundFuel;
    this.poutFuel = y[FU.p]!;
    this.toutFuel = y[FU.liqT]!;
    this.outputPortFuel.setOutput(this.fuel, this.poutFuel, this.toutFuel, this.mfoutFuel);
    this.mfoutOxidizer = this.mfBoundOx;
    this.poutOxidizer = y[OX.p]!;
    this.toutOxidizer = y[OX.liqT]!;
    this.outputPortOxidizer.setOutput(this.oxidizer, this.poutOxidizer, this.toutOxidizer, this.mfoutOxidizer);

    this.poxt = y[OX.p]! / 1e5;
    this.tGOxT = y[OX.gasT]!;
    this.tLOxT = y[OX.liqT]!;
    this.PFuT = y[FU.p]! / 1e5;
    this.tGFuT = y[FU.gasT]!;
    this.tLFuT = y[FU.liqT]!;
    return converged ? STEP_OK : STEP_AGAIN;
  }

  override backIterStep(): number {
    // Both checks run (and log) for both outlets before the result is returned.
    const fuOk = this.acceptsOutletRequest(this.outputPortFuel, 'fuel');
    const oxOk = this.acceptsOutletRequest(this.outputPortOxidizer, 'oxidizer');
    this.mfBoundFuel = this.deliverable(this.outputPortFuel.boundaryMassflow, this.YK[FU.liqMass]!, this.MLBR, 'fuel');
    this.mfBoundOx = this.deliverable(this.outputPortOxidizer.boundaryMassflow, this.YK[OX.liqMass]!, this.MLOX, 'oxidizer');
    this.inputPortFuelPressureGas.setBoundary(this.fuPressGas, NO_BOUNDARY, NO_BOUNDARY, this.mfBoundFuelPress);
    this.inputPortOxidizerPressureGas.setBoundary(this.oxPressGas, NO_BOUNDARY, NO_BOUNDARY, this.mfBoundOxPress);
    return fuOk && oxOk ? STEP_OK : STEP_ERROR;
  }

  /**
   * The outflow the tank can give for a demand: under `corrected` (`quirks.tankDeliversWhenEmpty`
   * off) no more than the liquid above the unusable residual (RESIDUAL_FRACTION of the load) within
   * one step; once it is reached the outlet runs dry and the engine stops for want of propellant.
   */
  private deliverable(demand: number, liquid: number, load: number, label: string): number {
    if (this.ctx.quirks.tankDeliversWhenEmpty) return demand;
    const available = Math.max(0, liquid - RESIDUAL_FRACTION * load) / (this.ctx.time.stepSize / 1000);
    if (demand <= available) return demand;
    this.ctx.log.warnOnce(`Tank: ${label} exhausted down to the unusable residual; the outlet runs dry`, this.name);
    return available;
  }

  /** A liquid outlet can only take a mass-flow demand, not a pressure or temperature one. */
  private acceptsOutletRequest(p: FluidPort, label: string): boolean {
    let ok = true;
    if (p.boundaryPressure >= 0.0) {
      this.ctx.log.info(`Error! Comp. '${this.name}': Pressure request on output port ${label} cannot be handled!`, this.name);
      ok = false;
    }
    if (p.boundaryTemperature >= 0.0) {
      this.ctx.log.info(`Error! Comp. '${this.name}': Temp. request on output port ${label} cannot be handled!`, this.name);
      ok = false;
    }
    return ok;
  }

  /** The derivative vector F(X, Y) of the tank DEQ system (pressurized mode). */
  private deqDeriv(x: number, y: ArrayLike<number>, f: Float64Array): void {
    const ox = this.oxTerms;
    const fu = this.fuTerms;
    f[OX.liqMass] = -1 * this.mfBoundOx;
    f[FU.liqMass] = -1 * this.mfBoundFuel;
    this.oxidizerGeometry(ox, y);
    this.fuelGeometry(fu, y);
    this.oxidizerHeatFlows(ox, y);
    this.fuelHeatFlows(fu, y);
    this.wallMasses(x, ox, fu);
    this.oxidizerRates(ox, y, f);
    this.fuelRates(fu, y, f);
  }

  /** Liquid density and volume, and the wetted areas at the level they give. */
  private oxidizerGeometry(t: CompartmentTerms, y: ArrayLike<number>): void {
    t.checkLiquid(y, OX);
    if (t.liquidNew) {
      t.rhoLiq = oxLiquidDensity(y[OX.liqT]!);
      t.vLiq = y[OX.liqMass]! / t.rhoLiq;
      // The level Σ c[i]·V^i (OSK's order), then its powers: through java-pow's IO, no double crosses a call.
      JAVA_POW_IO[0] = t.vLiq;
      javaPowSeriesStored(this.oxLevel);
      const level = JAVA_POW_IO[0]!;
      javaPowersStored(N_COEFF - 1, LEVEL_POWERS);
      if (level > this.HGOX) wettedAreas(t, this.oxCOutWSfc, this.oxCSepWSfc, this.oxSfc);
      else wettedAreas(t, this.oxCOutWSfc2, this.oxCSepWSfc2, this.oxSfc2);
    }
    t.outerGasArea = this.FAWO - t.outerLiqArea;
    t.sepGasArea = this.FTWO - t.sepLiqArea;
  }

  private fuelGeometry(t: CompartmentTerms, y: ArrayLike<number>): void {
    t.checkLiquid(y, FU);
    if (t.liquidNew) {
      t.rhoLiq = fuLiquidDensity(y[FU.liqT]!);
      t.vLiq = y[FU.liqMass]! / t.rhoLiq;
      JAVA_POW_IO[0] = t.vLiq;
      javaPowSeriesStored(this.fuLevel);
      const level = JAVA_POW_IO[0]!;
      javaPowersStored(N_COEFF - 1, LEVEL_POWERS);
      if (level > this.HGBR) wettedAreas(t, this.fuCOutWSfc, this.fuCSepWSfc, this.fuSfc);
      else wettedAreas(t, this.fuCOutWSfc2, this.fuCSepWSfc2, this.fuSfc2);
    }
    t.outerGasArea = this.FAWB - t.outerLiqArea;
    t.sepGasArea = this.FTWB - t.sepLiqArea;
  }

  /** Oxidizer side: properties of the gas (helium + N2O4 vapour) and of the liquid, then the heat flows. */
  private oxidizerHeatFlows(t: CompartmentTerms, y: ArrayLike<number>): void {
    const mHe = y[OX.heMass]!;
    const tGas = y[OX.gasT]!;
    const tLiq = y[OX.liqT]!;
    const p = y[OX.p]!;
    const mdo = this.MDO;
    t.rGas = (mHe * R_HELIUM + mdo * R_OX_VAPOUR) / (mHe + mdo);
    const rhoGas = p / (t.rGas * tGas);
    const pVapour = (mdo * R_OX_VAPOUR * tGas) / y[OX.gasV]!;
    const pHe = p - pVapour;

    // Molar fractions in the gas phase.
    const molHe = mHe / M_HELIUM;
    const molOx = mdo / M_OXIDIZER;
    const molSum = molHe + molOx;
    const xHe = molHe / molSum;
    const xOx = molOx / molSum;

    // Transport properties, heat capacities and Prandtl numbers.
    const etaVapour = (-1.241265 + 8.57137e-3 * tGas) * 1e-5;
    const he = this.heOx;
    he.pPa = pHe;
    he.tK = tGas;
    updateHelium(he);
    let etaGas = he.eta * xHe * SQRT_M_HELIUM;
    etaGas = etaGas + etaVapour * xOx * SQRT_M_OXIDIZER;
    etaGas = etaGas / (xHe * SQRT_M_HELIUM + xOx * SQRT_M_OXIDIZER);
    const lamVapour = 0.08223 - 2.026e-4 * tGas;
    const lamGas = lamVapour * xOx + he.lambda * xHe;
    const cpVapour = 361.7617 + 2.035667 * tGas - 1.248147e-3 * (tGas * tGas);
    t.cvGasTotal = mdo * (cpVapour - R_OX_VAPOUR) + mHe * CV_HELIUM;
    const cpGas = (CP_HELIUM * mHe + cpVapour * mdo) / (mHe + mdo);
    const prGas = (cpGas * etaGas) / lamGas;
    if (t.liquidNew) {
      const tl = LIQUID_T_POWERS;
      JAVA_POW_IO[0] = tLiq;
      javaPowersStored(4, tl);
      const tLiq2 = tLiq * tLiq;
      let etaLiq = 7.533e-3 - 6.167e-5 * tLiq + 2.055e-7 * tLiq2;
      etaLiq = etaLiq - 3.234e-10 * tl[3]! + 1.966e-13 * tl[4]!;
      const lamLiq = -0.13791 + 2.3304e-3 * tLiq - 4.7897e-6 * tLiq2;
      let cpLiq = -1.78232e4 + 1.9312e2 * tLiq - 0.65038 * tLiq2;
      cpLiq = cpLiq + 7.4106e-4 * tl[3]!;
      t.cpLiq = cpLiq;
      t.nueLiq = etaLiq / t.rhoLiq;
      t.prLiq = (cpLiq * etaLiq) / lamLiq;
      t.lamLiq = lamLiq;
    }
    t.charLen = this.CHARMO;
    t.nueGas = etaGas / rhoGas;
    t.prGas = prGas;
    t.lamGas = lamGas;
    heatFlows(t, y, OX);
  }

  /** Fuel side: properties of the helium and of the liquid, then the heat flows. */
  private fuelHeatFlows(t: CompartmentTerms, y: ArrayLike<number>): void {
    const tLiq = y[FU.liqT]!;
    const he = this.heFu;
    he.pPa = y[FU.p]!;
    he.tK = y[FU.gasT]!;
    updateHelium(he);
    if (t.liquidNew) {
      const tLiq2 = tLiq * tLiq;
      const lamLiq = 0.14246 + 9.211e-4 * tLiq - 1.9029e-6 * tLiq2;
      let etaLiq = 36.77076 - 0.385516 * tLiq + 1.263832e-3 * tLiq2;
      JAVA_POW_IO[0] = tLiq;
      javaPowIntStored(3);
      etaLiq = etaLiq - 1.40667e-6 * JAVA_POW_IO[0]!;
      det.IO[0] = 10;
      det.IO[1] = etaLiq;
      det.powStored();
      etaLiq = det.IO[0]!;
      t.cpLiq = 2.7331e3 - 7.2365e-2 * tLiq + 2.4762e-3 * tLiq2;
      t.nueLiq = etaLiq / t.rhoLiq;
      t.prLiq = (t.cpLiq * etaLiq) / lamLiq;
      t.lamLiq = lamLiq;
    }
    t.charLen = this.CHARMB;
    t.nueGas = he.nue;
    t.prGas = (CP_HELIUM * he.eta) / he.lambda;
    t.lamGas = he.lambda;
    heatFlows(t, y, FU);
  }

  /**
   * Wall masses (the separation wall split in two halves, one per compartment) and the rates of
   * the gas-side ones since the previous time step.
   */
  private wallMasses(x: number, ox: CompartmentTerms, fu: CompartmentTerms): void {
    this.MAWGO = this.FMAWO * ox.outerGasArea;
    ox.mOuterLiq = this.FMAWO * ox.outerLiqArea;
    this.MTWGO = (this.FMTW * ox.sepGasArea) / 2;
    ox.mSepLiq = (this.FMTW * ox.sepLiqArea) / 2;
    this.MAWGB = this.FMAWB * fu.outerGasArea;
    fu.mOuterLiq = this.FMAWB * fu.outerLiqArea;
    this.MTWGB = (this.FMTW * fu.sepGasArea) / 2;
    fu.mSepLiq = (this.FMTW * fu.sepLiqArea) / 2;
    if (x === 0 || !this.wallMassesKnown) {
      this.MAWGOA = this.MAWGO;
      this.MTWGOA = this.MTWGO;
      this.MAWGBA = this.MAWGB;
      this.MTWGBA = this.MTWGB;
    }
    const dtPrev = x - this.ZEITA;
    ox.mdotOuterGas = (this.MAWGO - this.MAWGOA) / dtPrev;
    ox.mdotSepGas = (this.MTWGO - this.MTWGOA) / dtPrev;
    fu.mdotOuterGas = (this.MAWGB - this.MAWGBA) / dtPrev;
    fu.mdotSepGas = (this.MTWGB - this.MTWGBA) / dtPrev;
  }

  /** Oxidizer rates: liquid temperature, gas volume, helium mass and gas temperature, walls. */
  private oxidizerRates(t: CompartmentTerms, y: ArrayLike<number>, f: Float64Array): void {
    const mHe = y[OX.heMass]!;
    const tGas = y[OX.gasT]!;
    const p = y[OX.p]!;
    const mdo = this.MDO;
    const ko = t.cvGasTotal;
    const hIn = CP_HELIUM * this.THEINO;
    const vOut = (-1 * f[OX.liqMass]!) / t.rhoLiq;
    const sumGas = heatIntoGas(t);
    const mr = t.rGas * (mHe + mdo);
    const lO = hIn - tGas * CV_HELIUM + (ko * p * y[OX.gasV]! * R_HELIUM) / (mr * mr);
    f[OX.liqT] = heatIntoLiquid(t) / (y[OX.liqMass]! * t.cpLiq);
    f[OX.gasV] = vOut + (t.vLiq * f[OX.liqT]! * (RHO_OX_D + 2 * RHO_OX_E * y[OX.liqT]!)) / t.rhoLiq;
    const dV = f[OX.gasV]!;
    f[OX.heMass] = (p * dV - sumGas + (dV * p * ko) / (t.rGas * (mHe + mdo))) / lO;
    f[OX.gasT] = (f[OX.heMass]! * (hIn - CV_HELIUM * tGas) + sumGas - p * dV) / ko;
    f[OX.p] = 0;
    if (this.blowdownOx) this.blowdownRates(OX, mHe + mdo, t.rGas, ko, sumGas, y, f);
    t.wallCp = this.SPWKO;
    t.mOuterGas = this.MAWGO;
    t.mSepGas = this.MTWGO;
    wallRates(t, y, f, OX, false);
  }

  /** Fuel rates: helium mass and gas temperature, liquid temperature, gas volume, walls. */
  private fuelRates(t: CompartmentTerms, y: ArrayLike<number>, f: Float64Array): void {
    const mHe = y[FU.heMass]!;
    const tGas = y[FU.gasT]!;
    const hIn = CP_HELIUM * this.THEINB;
    const vOut = (-1 * f[FU.liqMass]!) / t.rhoLiq;
    const sumLiq = heatIntoLiquid(t);
    const vRate = (RHO_FU_D * t.vLiq * sumLiq) / (y[FU.liqMass]! * t.cpLiq * t.rhoLiq) + vOut;
    const fb = (vRate * tGas) / y[FU.gasV]!;
    f[FU.p] = 0;
    f[FU.heMass] = (-1 * heatIntoGas(t) + mHe * CV_HELIUM * fb + vRate * y[FU.p]!) / hIn;
    f[FU.gasT] = (-f[FU.heMass]! * tGas) / mHe + fb;
    f[FU.liqT] = sumLiq / (t.cpLiq * y[FU.liqMass]!);
    f[FU.gasV] = (f[FU.liqT]! * RHO_FU_D * t.vLiq) / t.rhoLiq + vOut;
    if (this.blowdownFu) this.blowdownRates(FU, mHe, R_HELIUM, mHe * CV_HELIUM, heatIntoGas(t), y, f);
    t.wallCp = this.SPWKB;
    t.mOuterGas = this.MAWGB;
    t.mSepGas = this.MTWGB;
    wallRates(t, y, f, FU, true);
  }

  /**
   * Blowdown (manual eq. 11.47–11.49; 11.49's second term needs the T that p = mRT/V gives): a
   * closed gas volume of mass m, gas constant r and heat capacity mcv, heated by q, expanding at
   * the gas-volume rate already in f.
   */
  private blowdownRates(s: StateSlots, m: number, r: number, mcv: number, q: number, y: ArrayLike<number>, f: Float64Array): void {
    const v = y[s.gasV]!;
    const dV = f[s.gasV]!;
    f[s.heMass] = 0;
    f[s.gasT] = (q - y[s.p]! * dV) / mcv;
    f[s.p] = (m * r * f[s.gasT]!) / v - (m * r * y[s.gasT]! * dV) / (v * v);
  }
}
