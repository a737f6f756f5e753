/**
 * Physics profiles: which model library a simulation is built from and which of OSK 3.7's
 * quirks its models reproduce. `osk-3.7` keeps every quirk (the Java reference tables, digit
 * for digit); `corrected` (the default) drops them. Each quirk is one field of `Quirks`; the
 * README's "OSK 3.7 behaviour" table has one row per field (tests/profile.test.ts checks both).
 * Models read the switches from their context (`ctx.quirks`).
 */
import type { ModelClass } from './model.js';
import { standardLibrary } from '../models/index.js';

export type PhysicsName = 'osk-3.7' | 'corrected';

/** OSK class name → model class. */
export type ModelLibrary = ReadonlyMap<string, ModelClass>;

/** `true` = behave as OSK 3.7 does. Every field is one row of the README table. */
export interface Quirks {
  /** Kernel: epsrel = epsabs = 0.05 for every integrator, whatever SimKernel relAccuracy/absAccuracy say. */
  readonly fixedAccuracy: boolean;
  /** Table: the first row is stamped with the clock's readable before the first step (1970-01-01). */
  readonly firstRowAtUnixEpoch: boolean;
  /** Table: logOutput start/end are read but ignored (every step is written). */
  readonly logOutputWindowIgnored: boolean;
  /**
   * Kernel and ScStructure: nothing is passed on before the first step — subscribers see their own
   * initial values in step 1 (the structure flies it without the engine's thrust while the tank
   * already delivers the ignition flow), and the structure's outputs are unset in the first row.
   */
  readonly firstStepFromUnsetState: boolean;
  /** DEqSys: the error norm keeps only positive differences (Norm.NORM decrements negatives). */
  readonly normIgnoresNegative: boolean;
  /** TankT1: DEqSys may call the derivatives at most 4 times (IFMAX): one England step per time step. */
  readonly tankIntegratorFourCalls: boolean;
  /** π truncated: 3.14159 (HPBottleT1 geometry), 3.1415 (PipeT1), 3.14159265 (ScStructure's Zeile conversion). */
  readonly truncatedPi: boolean;
  /** PipeT1, FilterT1, PRegT1: the Nusselt exponent 2/3 is integer division (0). */
  readonly nusseltIntegerExponent: boolean;
  /** PipeT1, FilterT1, PRegT1: below Re 2300 Re is set to 1000, which makes Nu and the heat flow 0. */
  readonly laminarNoHeatTransfer: boolean;
  /** JunctionT1: the split factor's secant is unbounded: inlets at different pressures drive it past 0 or 1 (negative demands, NaN). */
  readonly junctionSplitUnbounded: boolean;
  /** SplitT1: both demands 0 with inflow gives NaN flows (0/0). */
  readonly splitNaNAtZeroDemand: boolean;
  /** TankT1: the first wall-mass rates start from M = 0 at t = −0.5 s. */
  readonly tankFirstWallRateFromZero: boolean;
  /** TankT1: any outflow demand is met, also after the liquid is gone (its mass goes negative, then NaN). */
  readonly tankDeliversWhenEmpty: boolean;
  /** TankT1: blowdown mode (manual §11.8.4) is never entered; gas pressures always come from the inlets. */
  readonly tankBlowdownNeverEnabled: boolean;
  /** PRegT1: the outlet pressure follows the polynomial even above the inlet pressure (an emptied bottle still "feeds" the set point). */
  readonly regulatorAboveInletPressure: boolean;
  /** FluidFlowValve: the pressure drop divides by a fixed 5.0 kg/s instead of referenceMassFlow. */
  readonly valveFixedReferenceFlow: boolean;
  /** FluidFlowValve and Engine: `localtime` gains 0.5 per time step whatever the step size. */
  readonly clockHalfSecondPerStep: boolean;
  /** EngineController: the ramp falls 0.001 per 0.5 s (1 → 0 in 500 s), not to 0 in 200 s (§11.10). */
  readonly controllerRamp500s: boolean;
  /** Engine: an exactly-zero fuel or oxidizer flow gives 100 N placeholder thrust. */
  readonly engineOffPlaceholderThrust: boolean;
  /** Engine: a spurious ε/t1 term in the Newton derivative of the exit-pressure iteration. */
  readonly engineNewtonSpuriousTerm: boolean;
  /** Engine: the c* and κ polynomials evaluated at any O/F, far outside the range they were fitted over. */
  readonly engineFitsUnbounded: boolean;
  /** Engine atmosphere: lower-stratosphere pressure constant 22.56 kPa (NASA's model has 22.65). */
  readonly atmosphereStratosphere2256: boolean;
  /** ScStructure: the "RK4" is semi-implicit Euler with gravity held over the step. */
  readonly structureSemiImplicitEuler: boolean;
  /** ScStructure: the mass is the input's scMass for ever, whatever leaves the tanks. */
  readonly structureMassConstant: boolean;
  /** ScStructure: thrust along the last step's displacement, only tVec[0] (magnitude) used. */
  readonly thrustAlongDisplacement: boolean;
  /** ScStructure: the end-of-step state goes to ECEF with the start-of-step time. */
  readonly ecefFromStartOfStepTime: boolean;
  /** ScStructure: ECI→ECEF turns by GMST after the nutation matrix (no equation of the equinoxes). */
  readonly ecefByMeanSiderealTime: boolean;
  /** ScStructure: TT − TAI written 32.194 s, and GPS − UTC fixed at 15 s. */
  readonly ttMinusTaiTypo: boolean;
  /** ScStructure: Bowring's first eccentricity cut to 0.08181919. */
  readonly truncatedEccentricity: boolean;
  /** OSKGravityModel: Earth orientation from the input's timeOriginMJD (JAT's wall-clock date). */
  readonly gravityClockFromWallClock: boolean;
  /** OSKGravityModel: JAT adds 1.0 to the file's GM and reference radius. */
  readonly grvFileAddsOne: boolean;
  /** OSKGravityModel: JAT's leap-second table ends at 32 s (1999). */
  readonly leapSecondTable1999: boolean;
  /** OSKGravityModel: `order` is passed as the degree (and `degree` as the order). */
  readonly gravityOrderAsDegree: boolean;
}

export type QuirkName = keyof Quirks;

export const OSK37_QUIRKS: Quirks = Object.freeze({
  fixedAccuracy: true,
  firstRowAtUnixEpoch: true,
  logOutputWindowIgnored: true,
  firstStepFromUnsetState: true,
  normIgnoresNegative: true,
  tankIntegratorFourCalls: true,
  truncatedPi: true,
  nusseltIntegerExponent: true,
  laminarNoHeatTransfer: true,
  junctionSplitUnbounded: true,
  splitNaNAtZeroDemand: true,
  tankFirstWallRateFromZero: true,
  tankBlowdownNeverEnabled: true,
  tankDeliversWhenEmpty: true,
  regulatorAboveInletPressure: true,
  valveFixedReferenceFlow: true,
  clockHalfSecondPerStep: true,
  controllerRamp500s: true,
  engineOffPlaceholderThrust: true,
  engineNewtonSpuriousTerm: true,
  engineFitsUnbounded: true,
  atmosphereStratosphere2256: true,
  structureSemiImplicitEuler: true,
  structureMassConstant: true,
  thrustAlongDisplacement: true,
  ecefFromStartOfStepTime: true,
  ecefByMeanSiderealTime: true,
  ttMinusTaiTypo: true,
  truncatedEccentricity: true,
  gravityClockFromWallClock: true,
  grvFileAddsOne: true,
  leapSecondTable1999: true,
  gravityOrderAsDegree: true,
});

export const QUIRK_NAMES: readonly QuirkName[] = Object.freeze(Object.keys(OSK37_QUIRKS) as QuirkName[]);

export const CORRECTED_QUIRKS: Quirks = Object.freeze(
  Object.fromEntries(QUIRK_NAMES.map((q) => [q, false])) as unknown as Quirks,
);

export interface SimulationProfile {
  readonly name: PhysicsName;
  readonly library: ModelLibrary;
  readonly quirks: Quirks;
}

export const OSK37_PROFILE: SimulationProfile = Object.freeze({ name: 'osk-3.7', library: standardLibrary, quirks: OSK37_QUIRKS });
export const CORRECTED_PROFILE: SimulationProfile = Object.freeze({ name: 'corrected', library: standardLibrary, quirks: CORRECTED_QUIRKS });

export const PHYSICS_NAMES: readonly PhysicsName[] = ['osk-3.7', 'corrected'];

export function profileByName(name: string): SimulationProfile {
  if (name === 'osk-3.7') return OSK37_PROFILE;
  if (name === 'corrected') return CORRECTED_PROFILE;
  throw new Error(`unknown physics profile "${name}" (known: ${PHYSICS_NAMES.join(', ')})`);
}

/** A profile with one library swapped, e.g. the standard models plus a test's own. */
export function withLibrary(profile: SimulationProfile, library: ModelLibrary): SimulationProfile {
  return { name: profile.name, library, quirks: profile.quirks };
}

/** A profile with some quirks switched (tests flip one quirk at a time). */
export function withQuirks(profile: SimulationProfile, quirks: Partial<Quirks>): SimulationProfile {
  return { name: profile.name, library: profile.library, quirks: { ...profile.quirks, ...quirks } };
}
