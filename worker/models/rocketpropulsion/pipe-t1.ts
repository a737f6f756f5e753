/**
 * PipeT1: helium line with 10 thermal wall segments (Java PipeT1; manual §11.3). Friction pressure drop from
 * the inlet state (Colebrook), wall-to-gas heat marched segment by segment; the time step cools
 * or warms the wall segments with the heat flows.
 */
import { defineModel, manipulatable, STEP_OK } from '../../kernel/model.js';
import { CP_HELIUM, updateHelium } from '../../physics/helium.js';
import { ALPHA_IO, marchWallHeat } from '../../physics/gas-heat-transfer.js';
import { GasLineElement, MIN_FLOW, UP_BACKITER_VARIABLES, GAS_LINE_PORTS, LINE_GEOMETRY_VARIABLES, lineStateVariables } from './gas-boundary.js';
import * as det from '../../physics/det-math.js';

const SEGMENTS = 10;
/** `quirks.truncatedPi`: the flow velocity and the time step use 3.1415 (the iteration's heat flow Math.PI). */
const PI_PIPE = 3.1415;
/** Roughness is clamped in place to at most this [m]. */
const MAX_ROUGHNESS = 5e-2;

/**
 * Darcy friction factor. Laminar 64/Re up to a transition Re found by 6 fixed-point steps, else
 * 6 Colebrook iterations. OSK 3.7 behaviour, kept in both profiles: the roughness enters as an absolute length k [m], not
 * the relative roughness k/d.
 */
export function frictionFactor(re: number, k: number): number {
  FRICTION_IO[0] = re;
  FRICTION_IO[1] = k;
  FRICTION_IO[2] = laminarBound(k);
  frictionFactorStored();
  return FRICTION_IO[0]!;
}

/**
 * Re, the roughness k and laminarBound(k) in, the friction factor out (in FRICTION_IO[0]): the
 * pipe's iteration passes no doubles to a call V8 may not inline, which would box each one.
 */
const FRICTION_IO = new Float64Array(3);

/** The Re up to which frictionFactor is laminar: it depends on the roughness only. */
function laminarBound(k: number): number {
  let reBound = 1000;
  for (let i = 0; i < 6; i++) {
    const root = 16 * det.log10((2.51 * 0.125) / Math.sqrt(reBound) + k / 3.71);
    reBound = root * root; // pow(v, 2) is fdlibm's exact v·v (det-math.ts), here and below
  }
  return reBound;
}

/** frictionFactor of FRICTION_IO's Re, k and laminar bound, into FRICTION_IO[0]. */
function frictionFactorStored(): void {
  const re = FRICTION_IO[0]!;
  const k = FRICTION_IO[1]!;
  if (re < 1) FRICTION_IO[0] = 0;
  else if (re <= FRICTION_IO[2]!) FRICTION_IO[0] = 64 / re;
  else {
    let la = 0.0515;
    // log10 through det-math's IO: V8 does not always inline det.log10 here, and the call then boxes its doubles
    const io = det.IO;
    for (let i = 0; i < 6; i++) {
      io[0] = 2.51 / re / Math.sqrt(la) + k / 3.71;
      det.log10Stored();
      const lg = io[0]!;
      la = 0.25 / (lg * lg);
    }
    FRICTION_IO[0] = la;
  }
}

export class PipeT1 extends defineModel(
  {
    className: 'org.opensimkit.models.rocketpropulsion.PipeT1',
    solver: { name: 'Euler', maxStep: 10.0, minStep: 0.001 },
    lists: ['timeStep'],
    summary: 'Helium pipe with 10 thermal wall segments',
    ports: GAS_LINE_PORTS,
    variables: {
      ...LINE_GEOMETRY_VARIABLES,
      specificMass: manipulatable.double('kg/m', 'Wall mass per length'),
      surfaceRoughness: manipulatable.double('m', 'Absolute wall roughness (clamped to 0.05 m)'),
      temperatures: manipulatable.array(SEGMENTS, 'K', 'Wall temperature of each segment'),
      qHFlow: manipulatable.array(SEGMENTS, 'W', 'Wall-to-gas heat flow of each segment'),
      massPElem: manipulatable.double('kg', 'Wall mass of one segment (set by init)'),
      ...lineStateVariables('manipulatable'),
      ...UP_BACKITER_VARIABLES,
    },
  },
  GasLineElement,
) {
  /** Marching gas temperature; left at the outlet value by the iteration. */
  tstatin = 0;
  /** laminarBound of the roughness it was computed for (the roughness can be set between steps). */
  private boundRoughness = NaN;
  private reBound = 0;
  /** The friction factor of the last iteration and the Re it is for. */
  private friction = 0;
  private frictionRe = NaN;
  /** OSK's info line when the gas warms by more than 10 K here: made once (in a burn it fires every iteration). */
  private readonly warmingMessage = `Temp. change > 10 deg. in pipe '${this.name}'`;

  override init(): void {
    this.massPElem = (this.specificMass * this.length) / SEGMENTS;
  }

  /**
   * The wall-to-gas heat flows qHFlow from tstatin on, leaving tstatin at the outlet. Under
   * `quirks.laminarNoHeatTransfer` OSK 3.7's linear αA·ΔT/10 per segment (with its π: the
   * iteration's is Math.PI, the time step's 3.1415 under `quirks.truncatedPi`).
   */
  private march(pi: number): void {
    if (!this.ctx.quirks.laminarNoHeatTransfer) {
      marchWallHeat(this);
      return;
    }
    for (let j = 0; j < SEGMENTS; j++) {
      const q = (this.alfa * pi * this.innerDiameter * this.length * (this.temperatures[j]! - this.tstatin)) / 10;
      this.qHFlow[j] = q;
      this.tstatin = this.tstatin + q / (this.mfin * CP_HELIUM);
    }
  }


  override timeStep(_time: number, dt: number): number {
    this.readInlet();
    if (this.mfin <= MIN_FLOW) return STEP_OK;
    const wallHeat = this.specificHeatCapacity;
    // OSK 3.7 behaviour, kept in both profiles: the march starts from tstatin as the last iteration left it (the outlet
    // temperature), not from tin. A segment's wall changes only after its own heat flow: the march comes first.
    this.march(this.ctx.quirks.truncatedPi ? PI_PIPE : Math.PI);
    for (let j = 0; j < SEGMENTS; j++) this.temperatures[j] = this.temperatures[j]! - (this.qHFlow[j]! * dt) / (this.massPElem * wallHeat);
    return STEP_OK;
  }

  override iterationStep(): number {
    const fluid = this.readInlet();
    if (this.mfin <= MIN_FLOW) return this.passThrough(fluid, this.pin);
    const d = this.innerDiameter;
    const he = this.gas;
    he.pPa = this.pin;
    he.tK = this.tin;
    updateHelium(he);
    const v = (4 * this.mfin) / (he.rho * (this.ctx.quirks.truncatedPi ? PI_PIPE : Math.PI) * (d * d));
    const re = (v * d) / he.nue;
    if (this.surfaceRoughness >= MAX_ROUGHNESS) this.surfaceRoughness = MAX_ROUGHNESS;
    if (!Object.is(this.surfaceRoughness, this.boundRoughness)) {
      this.boundRoughness = this.surfaceRoughness;
      this.reBound = laminarBound(this.surfaceRoughness);
      this.frictionRe = NaN;
    }
    // A function of Re and the roughness alone: a mesh pass that brings the same inlet again
    // (about half of them in an OSK 3.7 burn) gets the same factor.
    if (!Object.is(re, this.frictionRe)) {
      FRICTION_IO[0] = re;
      FRICTION_IO[1] = this.surfaceRoughness;
      FRICTION_IO[2] = this.reBound;
      frictionFactorStored();
      this.friction = FRICTION_IO[0]!;
      this.frictionRe = re;
    }
    const zeta = (this.friction * this.length) / d;
    this.pout = this.pin - (he.rho / 2) * (v * v) * zeta;

    ALPHA_IO[0] = re;
    this.updateAlfa();
    this.tstatin = this.tin;
    this.march(Math.PI);
    this.tout = this.tstatin;
    if (this.tout - this.tin > 10.0) this.ctx.log.info(this.warmingMessage, this.name);
    this.writeOutlet(fluid);
    return STEP_OK;
  }
}
