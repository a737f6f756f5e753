/**
 * Engine: bipropellant rocket engine (Java Engine; manual §11.12). Thrust = ṁ·c*·η_c*·cf·η_cf with c* and κ
 * as polynomials of the mixture ratio, the nozzle exit pressure from an isentropic area-ratio
 * equation (Newton iteration) and the ambient pressure from the NASA atmosphere fit.
 */
import { defineModel, manipulatable, readable, NO_BOUNDARY, STEP_AGAIN, STEP_OK } from '../../kernel/model.js';
import { nasaAtmosphere } from '../../physics/atmosphere.js';
import { IO as JAVA_POW_IO, javaPow, javaPowFromBase, javaPowers, javaPowersStored, newJavaPowBase, setJavaPowBase } from '../../physics/java-pow.js';

/** OSK's GLoad.load(): a constant 9.81 m/s². */
const G_LOAD = 9.81;
/** `quirks.clockHalfSecondPerStep`: localtime gains 0.5 per time step whatever the step size. */
const LOCALTIME_PER_STEP = 0.5;
/** `quirks.engineOffPlaceholderThrust`: with a zero fuel or oxidizer inflow OSK 3.7 reports 100 N. */
export const ENGINE_OFF_THRUST = 100.0;
/**
 * Flow separation (Summerfield, pe < 0.4·pa) sets cf = 1, in both profiles: a crude stand-in for
 * a separated-nozzle model that only matters at sea level, where the stage never fires.
 */
const FLOW_SEPARATION_CF = 1.0;
const SUMMERFIELD_RATIO = 0.4;
/** Inflow change [kg/s] below which the mesh iteration counts as converged. */
const FLOW_TOLERANCE = 0.005;
/** Newton start value and fallback for pe [Pa]; the iteration works on x = pe/pc. */
const NEWTON_START_PE = 1e3;
const NEWTON_FALLBACK_PE = 1e2;
const NEWTON_TOLERANCE = 0.00001;
const NEWTON_MAX_ITER = 100;

/**
 * Powers 0…6 of the mixture ratio the fits below are evaluated at, each as Java's Math.pow gives
 * it (javaPowers): filled once for both fits, with no double crossing a call.
 */
const OF_POWERS = new Float64Array(7);

/**
 * The fits at the O/F whose powers are in p, into out: the characteristic velocity c* [m/s] of
 * the mixture (CEA fit for ~20 bar chamber pressure) and the isentropic exponent κ of the
 * combustion gas. Written into out, not returned: a call V8 does not inline boxes its result.
 */
function evaluateFits(p: Float64Array, out: { cstar: number; k: number }): void {
  out.cstar = -0.1481 * p[6]! + 4.3126 * p[5]! - 50.87 * p[4]! + 309.5 * p[3]! - 1011.1 * p[2]! + 1549.9 * p[1]! + 880.12;
  out.k = -7e-7 * p[6]! - 0.0001 * p[5]! + 0.0034 * p[4]! - 0.0324 * p[3]! + 0.1493 * p[2]! - 0.3251 * p[1]! + 1.5081;
}

/**
 * O/F range of the c* and κ fits (Java Engine: "valid for chamber pressures of approx. 20 bar"; no
 * O/F range is given). Here the c* sextic has its one maximum (O/F 1.5) and falls on both sides,
 * and κ stays within 1.24–1.38; past O/F 4 κ climbs above 1.4 (by 5.5, not a combustion gas)
 * and the sextic plunges (−162 km/s at O/F 15).
 */
export const OF_FIT_RANGE: readonly [number, number] = [0.5, 4.0];

/**
 * c* and κ outside the fits' range (`quirks.engineFitsUnbounded` off): κ held at the range edge,
 * c* scaled from the edge as a mixture whose limiting propellant is diluted by the excess one:
 * the heat released scales with the limiting propellant's share of the mass, and c* with the
 * square root of the chamber temperature — 1/(1+O/F) fuel-limited, O/F/(1+O/F) oxidizer-limited.
 */
function beyondFitRange(of: number, out: { cstar: number; k: number }): void {
  const edge = of < OF_FIT_RANGE[0] ? OF_FIT_RANGE[0] : OF_FIT_RANGE[1];
  const share = (x: number) => (of < OF_FIT_RANGE[0] ? x / (1 + x) : 1 / (1 + x));
  javaPowers(edge, 6, OF_POWERS);
  evaluateFits(OF_POWERS, out);
  out.cstar = out.cstar * Math.sqrt(share(of) / share(edge));
}

/**
 * One Newton step on the area-ratio residual F(x) = ε/t1 − x^(−1/κ)·(1 − x^((κ−1)/κ))^(−1/2)
 * with its slope dF/dx, each power evaluated once (the same values the formula computes twice).
 * `spuriousTerm` (`quirks.engineNewtonSpuriousTerm`): OSK 3.7 adds the constant ε/t1 to the
 * derivative (it should vanish). It is small against the true slope at the reference's
 * operating point, so Newton still converges, in other steps.
 */
function areaRatioNewtonStep(spuriousTerm: boolean): void {
  const x = NEWTON[0]!;
  const k = NEWTON[1]!;
  const epsOverT1 = NEWTON[2]!;
  // four powers of x and two of u, each base's logarithm taken once (java-pow's bases); the
  // exponents and powers go through java-pow's IO, so no double crosses a call
  const io = JAVA_POW_IO;
  X_BASE[0] = x;
  setJavaPowBase(X_BASE);
  io[1] = (k - 1) / k;
  javaPowFromBase(X_BASE);
  const xPowA = io[0]!;
  io[1] = -1 / k;
  javaPowFromBase(X_BASE);
  const xPowB = io[0]!;
  io[1] = -1 - 1 / k;
  javaPowFromBase(X_BASE);
  const xPowC = io[0]!;
  io[1] = (k - 1) / k - 1;
  javaPowFromBase(X_BASE);
  const xPowD = io[0]!;
  const u = 1 - xPowA;
  U_BASE[0] = u;
  setJavaPowBase(U_BASE);
  io[1] = -0.5;
  javaPowFromBase(U_BASE);
  const uPowHalf = io[0]!;
  io[1] = -1.5;
  javaPowFromBase(U_BASE);
  const uPow = io[0]!;
  const f = epsOverT1 - xPowB * uPowHalf;
  const first = (-1 / k) * xPowC * uPowHalf;
  const slope = (spuriousTerm ? epsOverT1 : 0) - first + xPowB * (-((k - 1) / (2 * k)) * xPowD * uPow);
  NEWTON[0] = x - f / slope;
}

const X_BASE = newJavaPowBase();
const U_BASE = newJavaPowBase();

/** x, κ and ε/t1 into areaRatioNewtonStep, the next x out (NEWTON[0]): no double crosses its call. */
const NEWTON = new Float64Array(3);

const R = readable;

export class Engine extends defineModel({
  className: 'org.opensimkit.models.rocketpropulsion.Engine',
  solver: { name: 'none', maxStep: 10.0, minStep: 0.001 },
  lists: ['timeStep'],
  summary: 'Bipropellant rocket engine (thrust from c*, cf and the propellant inflows)',
  ports: {
    inputPortFuel: { type: 'PureLiquidPort', direction: 'in', description: 'Fuel inlet' },
    inputPortOxidizer: { type: 'PureLiquidPort', direction: 'in', description: 'Oxidizer inlet' },
  },
  variables: {
    referenceForce: manipulatable.double('N', 'Reference thrust'),
    ingnitionFuelFlow: manipulatable.double('kg/s', 'Fuel flow demanded at ignition'),
    ingnitionOxidizerFlow: manipulatable.double('kg/s', 'Oxidizer flow demanded at ignition'),
    alt: manipulatable.double('m', 'Altitude above ground for the ambient pressure'),
    ISP: R.double('s', 'Specific impulse'),
    pin0: R.double('Pa', 'Fuel inlet pressure'),
    tin0: R.double('K', 'Fuel inlet temperature'),
    pin1: R.double('Pa', 'Oxidizer inlet pressure'),
    tin1: R.double('K', 'Oxidizer inlet temperature'),
    mfin0: R.double('kg/s', 'Fuel inflow'),
    mfin1: R.double('kg/s', 'Oxidizer inflow'),
    requestedFuelFlow: R.double('kg/s', 'Fuel flow demanded from upstream'),
    requestedOxFlow: R.double('kg/s', 'Oxidizer flow demanded from upstream'),
    thrust: R.double('N', 'Engine thrust'),
    OF: R.double('', 'Mixture ratio oxidizer/fuel'),
    localtime: R.double('', 'Step counter: +0.5 per time step'),
    Ta: R.double('°C', 'Ambient temperature'),
    pa: R.double('Pa', 'Ambient pressure'),
    rhoa: R.double('kg/m^3', 'Ambient density'),
    cstar: R.double('m/s', 'Characteristic velocity'),
    cf: R.double('', 'Thrust coefficient'),
    areaRatio: R.double('', 'Nozzle area ratio (assumed)', { initial: 100.0 }),
    etaCstar: R.double('', 'Combustion efficiency', { initial: 0.94 }),
    etaCf: R.double('', 'Thrust coefficient efficiency', { initial: 0.99 }),
    thrustVector: R.array(4, 'N', 'Thrust and its direction x, y, z in the body frame'),
    pc: R.double('Pa', 'Chamber pressure'),
    pe: R.double('Pa', 'Nozzle exit pressure'),
    k: R.double('', 'Ratio of specific heats of the exhaust'),
  },
}) {
  override init(): void {
    this.localtime = 0.0;
    const v = this.thrustVector;
    v[0] = 0;
    v[1] = 1;
    v[2] = 0;
    v[3] = 0;
  }

  override timeStep(_time: number, dt: number): number {
    this.localtime += this.ctx.quirks.clockHalfSecondPerStep ? LOCALTIME_PER_STEP : dt;
    this.mfin0 = this.inputPortFuel.massflow;
    this.mfin1 = this.inputPortOxidizer.massflow;
    // The demand the next backward pass passes upstream.
    this.requestedFuelFlow = this.mfin0;
    this.requestedOxFlow = this.mfin1;

    if (this.mfin0 === 0.0 || this.mfin1 === 0.0) {
      // No combustion without both propellants: no thrust (OSK 3.7 reports a placeholder).
      this.thrust = this.ctx.quirks.engineOffPlaceholderThrust ? ENGINE_OFF_THRUST : 0.0;
      if (!this.ctx.quirks.engineOffPlaceholderThrust) this.ISP = 0.0;
      this.OF = 1.0;
      this.cstar = 0.0;
      this.cf = 0.0;
      this.writeThrustVector();
      return STEP_OK;
    }

    if (!nasaAtmosphere(this.alt, this, this.ctx.quirks.atmosphereStratosphere2256)) {
      this.ctx.log.error('Engine: Negative altitude', this.name);
      return STEP_AGAIN; // OSK returns -1 here
    }

    this.OF = this.mfin1 / this.mfin0;
    // The chamber pressure is taken as the mean of the two inlet pressures.
    this.pin0 = this.inputPortFuel.pressure;
    this.pin1 = this.inputPortOxidizer.pressure;
    this.pc = 0.5 * (this.pin0 + this.pin1);
    if (this.ctx.quirks.engineFitsUnbounded || (this.OF >= OF_FIT_RANGE[0] && this.OF <= OF_FIT_RANGE[1])) {
      JAVA_POW_IO[0] = this.OF;
      javaPowersStored(6, OF_POWERS);
      evaluateFits(OF_POWERS, this);
    } else {
      this.ctx.log.warnOnce(`Engine: mixture ratio OF outside the c* and k fits' range ${OF_FIT_RANGE.join('–')}: c* extrapolated as a diluted mixture, k held at the range edge`, this.name);
      beyondFitRange(this.OF, this);
    }
    const k = this.k;
    this.pe = this.newton(k, this.areaRatio, this.pc);

    if (this.pe < SUMMERFIELD_RATIO * this.pa) {
      this.ctx.log.debug('Engine: Flow separation in nozzle. Thrust value is not realistic', this.name);
      this.cf = FLOW_SEPARATION_CF;
    } else {
      this.cf =
        javaPow(
          ((2 * k * k) / (k - 1)) *
            javaPow(2 / (k + 1), (k + 1) / (k - 1)) *
            (1 - javaPow(this.pe / this.pc, (k - 1) / k)),
          0.5,
        ) +
        ((this.pe - this.pa) * this.areaRatio) / this.pc;
    }

    this.thrust = (this.mfin0 + this.mfin1) * this.cstar * this.etaCstar * this.cf * this.etaCf;
    this.ISP = (this.cstar * this.etaCstar * this.cf * this.etaCf) / G_LOAD;
    this.writeThrustVector();
    return STEP_OK;
  }

  /**
   * Nozzle exit pressure [Pa] for exponent k, area ratio ε and chamber pressure pc, by Newton's
   * method on x = pe/pc (isentropic 1-D flow). Also stores it in `pe`, as OSK does.
   */
  newton(k: number, areaRatio: number, pc: number): number {
    // t1 is constant; OSK evaluates it inside the loop with the same result.
    const t1 = javaPow(2 / (k + 1), 1 / (k - 1)) * javaPow((k + 1) / (k - 1), -0.5);
    const epsOverT1 = areaRatio / t1;
    let x = NEWTON_START_PE / pc;
    let prev = 0.0;
    let i = 0;
    while (Math.abs(prev - x) > NEWTON_TOLERANCE || i === 0) {
      i += 1;
      prev = x;
      NEWTON[0] = prev;
      NEWTON[1] = k;
      NEWTON[2] = epsOverT1;
      areaRatioNewtonStep(this.ctx.quirks.engineNewtonSpuriousTerm);
      x = NEWTON[0]!;
      if (i >= NEWTON_MAX_ITER || x < 0.0) {
        x = NEWTON_FALLBACK_PE / pc;
        this.ctx.log.debug('Engine: Iteration for nozzle exit pressure, no solution found', this.name);
        break;
      }
    }
    this.pe = x * pc;
    return this.pe;
  }

  override iterationStep(): number {
    const fuel = this.inputPortFuel;
    const ox = this.inputPortOxidizer;
    this.pin0 = fuel.pressure;
    this.tin0 = fuel.temperature;
    this.mfin0 = fuel.massflow;
    this.pin1 = ox.pressure;
    this.tin1 = ox.temperature;
    this.mfin1 = ox.massflow;
    if (
      Math.abs(this.mfin0 - this.requestedFuelFlow) < FLOW_TOLERANCE &&
      Math.abs(this.mfin1 - this.requestedOxFlow) < FLOW_TOLERANCE
    ) {
      return STEP_OK;
    }
    // Demand the flows just received and ask the mesh for another pass.
    this.requestedFuelFlow = this.mfin0;
    this.requestedOxFlow = this.mfin1;
    return STEP_AGAIN;
  }

  override backIterStep(): number {
    if (this.localtime === 0.0) {
      this.requestedFuelFlow = this.ingnitionFuelFlow;
      this.requestedOxFlow = this.ingnitionOxidizerFlow;
    }
    this.inputPortFuel.setBoundary('Fuel', NO_BOUNDARY, NO_BOUNDARY, this.requestedFuelFlow);
    this.inputPortOxidizer.setBoundary('Oxidizer', NO_BOUNDARY, NO_BOUNDARY, this.requestedOxFlow);
    return STEP_OK;
  }

  /** Element-wise: the provider/subscriber table hands this very array to the structure. */
  private writeThrustVector(): void {
    const v = this.thrustVector;
    v[0] = this.thrust;
    // Thrust along body x. (OSK 3.7 writes index 2 twice and never index 3, which keeps the 0
    // from init: the same numbers.)
    v[1] = 1;
    v[2] = 0;
    v[3] = 0;
  }
}
