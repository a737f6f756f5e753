/**
 * ScStructure: the spacecraft as a point mass in ECI (Java ScStructure.timeStep; manual §11.13). Each step it integrates
 * gravity plus thrust, converts the new state to ECEF with Zeile's algorithm, computes geodetic
 * lat/lon/alt (Bowring), a flight-path-aligned attitude quaternion and the Celestia outputs.
 *
 * Arrays shared through the provider/subscriber table (tVec, gravityAccel, scPositionECI) are
 * always read from the field at use time and scPositionECI/scVelocityECI are updated in place,
 * as in the Java, so the aliasing the reference numbers depend on works the same way.
 */
import { defineModel, manipulatable, readable, STEP_OK, type ModelContext } from '../../kernel/model.js';
import { TAI_MINUS_GPS, TT_MINUS_TAI, zeileEciToEcef, type ZeileOptions } from '../../physics/eci-ecef-zeile.js';
import { OSK37_WGS84_E, WGS84_E, bowringLatLonAlt } from '../../physics/geodetic.js';
import { taiMinusUtc } from '../../physics/jat-earth-ref.js';
import { zeroMat3 } from '../../physics/mat3.js';
import { isGravityField, isMassOnBoard, type GravityField, type MassOnBoard } from '../../physics/model-links.js';

/** 2000-01-01T00:00:00Z in Unix seconds. */
const UNIX_J2000_MIDNIGHT = 946684800;
const SECONDS_PER_DAY = 86400;
/** UT1 − UTC [s], and the GPS−UTC leap count that OSK 3.7 passes to eci2ecef (`quirks.ttMinusTaiTypo`). */
const UT1_MINUS_UTC = 0.0;
const OSK37_GPS_MINUS_UTC = 15;
/** MJD of 2000-01-01T00:00 UTC. */
const MJD_2000 = 51544;
/** Below this displacement norm [m] the thrust direction is taken as zero. */
const MIN_DISPLACEMENT = 0.0000001;
/** The Celestia socket port of the original 3.7 (SimVisThread). */
const CELESTIA_PORT = 1520;
/** Where in the step the classical Runge–Kutta stages sit, as fractions of dt. */
const RK4_FRACTIONS = [0, 0.5, 0.5, 1];

/**
 * `quirks.structureSemiImplicitEuler`: OSK 3.7's `integratorTimeStep` is written as RK4, but its
 * derivative returns the constant input, so it is one explicit Euler step:
 * x + (1/6)·dt·(k + 2k + 2k + k). Applied to v then r (with the new v) it makes the integrator
 * semi-implicit Euler.
 */
function constantRateRk4(state: number[], rate: ArrayLike<number>, dt: number): void {
  for (let i = 0; i < 3; i++) {
    const k = rate[i]!;
    state[i] = state[i]! + (1 / 6) * dt * (k + 2 * k + 2 * k + k);
  }
}

/** Unit vector of v into out; JAT's VectorN.mag is √(0 + Σ vᵢ²). */
function unitInto(v: ArrayLike<number>, out: number[]): number[] {
  const mag = Math.sqrt(0.0 + v[0]! * v[0]! + v[1]! * v[1]! + v[2]! * v[2]!);
  for (let i = 0; i < 3; i++) out[i] = v[i]! / mag;
  return out;
}

function crossInto(a: ArrayLike<number>, b: ArrayLike<number>, out: number[]): number[] {
  const x = a[1]! * b[2]! - a[2]! * b[1]!;
  const y = a[2]! * b[0]! - a[0]! * b[2]!;
  const z = a[0]! * b[1]! - a[1]! * b[0]!;
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

const M = manipulatable;
const R = readable;

export class ScStructure extends defineModel({
  className: 'org.opensimkit.models.structure.ScStructure',
  solver: { name: 'none', maxStep: 10.0, minStep: 0.001 },
  lists: ['timeStep'],
  summary: 'Point-mass spacecraft in ECI: gravity + thrust along the flight path, ECEF, lat/lon/alt, attitude',
  ports: {},
  variables: {
    gravityAccel: M.array(4, 'm/s^2', 'Gravity [|g|, unit vector x, y, z] in ECI, from the environment'),
    scMass: M.double('kg', 'Spacecraft mass: the whole vehicle under osk-3.7 physics, the dry mass under corrected'),
    totalMass: R.double('kg', 'Mass the thrust accelerates: scMass, plus what the bottles and tanks hold under corrected physics'),
    scVelocityECI: M.array(3, 'm/s', 'Velocity in ECI'),
    scPositionECI: M.array(3, 'm', 'Position in ECI'),
    tVec: M.array(4, 'N', 'Thrust [magnitude, direction x, y, z in the body frame], from the engine'),
    scVelocityX: R.double('m/s', 'ECI velocity, x'),
    scVelocityY: R.double('m/s', 'ECI velocity, y'),
    scVelocityZ: R.double('m/s', 'ECI velocity, z'),
    scPositionX: R.double('m', 'ECI position, x'),
    scPositionY: R.double('m', 'ECI position, y'),
    scPositionZ: R.double('m', 'ECI position, z'),
    scVelX_ECEF: R.double('m/s', 'ECEF velocity, x'),
    scVelY_ECEF: R.double('m/s', 'ECEF velocity, y'),
    scVelZ_ECEF: R.double('m/s', 'ECEF velocity, z'),
    scPosX_ECEF: R.double('m', 'ECEF position, x'),
    scPosY_ECEF: R.double('m', 'ECEF position, y'),
    scPosZ_ECEF: R.double('m', 'ECEF position, z'),
    scPosLat: R.double('rad', 'Geodetic latitude'),
    scPosLon: R.double('rad', 'Longitude'),
    scPosAlt: R.double('m', 'Altitude above the ellipsoid'),
    celestiaTime: M.string('Celestia time string of the step (original 3.7 visualisation)'),
    xPosition: M.double('km', 'Celestia position, x'),
    yPosition: M.double('km', 'Celestia position, y'),
    zPosition: M.double('km', 'Celestia position, z'),
    wQuat: M.double('', 'Attitude quaternion for Celestia, scalar part'),
    xQuat: M.double('', 'Attitude quaternion for Celestia, x'),
    yQuat: M.double('', 'Attitude quaternion for Celestia, y'),
    zQuat: M.double('', 'Attitude quaternion for Celestia, z'),
    visSocketNumber: M.int('Celestia socket port of the original 3.7', CELESTIA_PORT),
  },
}) {
  /** Internal state, named as the Java fields in the traces. */
  mjdMissionTime = 0;
  thrustMag = 0;
  thrustVecECI: number[] = [0, 0, 0];
  scPositionECI_prev: number[] = [0, 0, 0];
  scVelocityECI_prev: number[] = [0, 0, 0];
  scPositionECEF: number[] = [0, 0, 0];
  scVelocityECEF: number[] = [0, 0, 0];
  scPositionLatLonAlt: number[] = [0, 0, 0];
  /** ECI→body direction cosines, body axes as columns (DCM_ECI2BODY.A). */
  DCM_ECI2BODY = zeroMat3();
  /** JAT quaternion, vector part first, scalar last. */
  quaternionInComponent: number[] = [0, 0, 0, 0];

  private readonly totalAcc = [0, 0, 0];
  /** RK4 work arrays: stage state (r, v) and the four rates of r and of v. */
  private readonly stageR = [0, 0, 0];
  private readonly stageV = [0, 0, 0];
  private readonly kr: number[][] = [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]];
  private readonly kv: number[][] = [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]];
  /** Time [s] and mass [kg] of the stage being evaluated. */
  private stageTime = 0;
  private stageMass = 0;
  private readonly stageG = [0, 0, 0];
  private readonly thrustDir = [0, 0, 0];
  /** The model links of `corrected` physics, found at the first step among ctx.models. */
  private gravityField: GravityField | null | undefined;
  private massHolders: readonly MassOnBoard[] | undefined;
  /** Zeile's options under this profile (made once: the quirks do not change during a run). */
  private zeileOptions: ZeileOptions | undefined;
  /** On-board mass at the previous step [kg] (its rate makes the mass fall within a step). */
  private previousTotalMass = NaN;
  /** On-board mass at the start of the step being integrated [kg]. */
  private stepStartMass = NaN;
  private readonly displacement = [0, 0, 0];
  private readonly unitR = [0, 0, 0];
  private readonly xBody = [0, 0, 0];
  private readonly yBody = [0, 0, 0];
  private readonly zBody = [0, 0, 0];

  override init(): void {
    this.mjdMissionTime = this.missionDaysSince2000();
    this.thrustMag = 0.0;
    // In place, as the Java: after the first provider copy tVec is the engine's array.
    this.tVec.fill(0, 0, 4);
    this.thrustVecECI.fill(0);
    this.totalMass = this.scMass;
    this.previousTotalMass = NaN;
    this.stepStartMass = NaN;
    for (let i = 0; i < 3; i++) {
      this.scPositionECI_prev[i] = this.scPositionECI[i]!;
      this.scVelocityECI_prev[i] = this.scVelocityECI[i]!;
    }
  }

  /** Days since 2000-01-01T00:00 UTC at the start of the step. */
  private missionDaysSince2000(): number {
    return (this.ctx.time.getSimulatedMissionTimeAsDouble() - UNIX_J2000_MIDNIGHT) / SECONDS_PER_DAY;
  }

  override timeStep(time: number, dt: number): number {
    const q = this.ctx.quirks;
    this.celestiaTime = this.ctx.time.getCelestiaUTCJulian2000();
    this.mjdMissionTime = this.missionDaysSince2000();
    const r = this.scPositionECI;
    const v = this.scVelocityECI;
    const g = this.gravityAccel;

    // OSK 3.7 (`quirks.thrustAlongDisplacement`): thrust acts along the last step's displacement.
    const d = this.displacement;
    for (let i = 0; i < 3; i++) d[i] = r[i]! - this.scPositionECI_prev[i]!;
    const norm = Math.sqrt(0.0 + d[0]! * d[0]! + d[1]! * d[1]! + d[2]! * d[2]!);
    for (let i = 0; i < 3; i++) this.thrustVecECI[i] = norm <= MIN_DISPLACEMENT ? 0.0 : d[i]! / norm;
    this.thrustMag = this.tVec[0]!;

    const massRate = this.updateMass(dt);
    let inverseMass = 0.0;
    if (this.totalMass >= 0.0) inverseMass = 1.0 / this.totalMass;
    else this.ctx.log.warnOnce(`S/C mass is negative(${this.totalMass})!`, this.name);

    for (let i = 0; i < 3; i++) this.scVelocityECI_prev[i] = v[i]!;
    for (let i = 0; i < 3; i++) this.scPositionECI_prev[i] = r[i]!;
    if (q.structureSemiImplicitEuler) {
      const acc = this.totalAcc;
      this.thrustDirection(r, v, this.thrustDir);
      for (let i = 0; i < 3; i++) {
        acc[i] =
          this.thrustMag === 0.0
            ? g[i + 1]! * g[0]!
            : g[i + 1]! * g[0]! + this.thrustDir[i]! * this.thrustMag * inverseMass;
      }
      constantRateRk4(v, acc, dt);
      constantRateRk4(r, v, dt);
    } else {
      this.rk4Step(time, dt, massRate);
    }

    // OSK 3.7 (`quirks.ecefFromStartOfStepTime`): the end-of-step state is rotated with the
    // start-of-step time.
    this.publishState(q.ecefFromStartOfStepTime ? this.mjdMissionTime : this.mjdMissionTime + dt / SECONDS_PER_DAY);
    this.updateAttitude();
    return STEP_OK;
  }

  /** Under `corrected` (`quirks.firstStepFromUnsetState`) the first row shows the starting mass, position and attitude. */
  override start(): void {
    if (this.ctx.quirks.firstStepFromUnsetState) return;
    this.updateMass(0);
    this.publishState(this.missionDaysSince2000());
    this.updateAttitude();
  }

  /** The state in ECEF at `jd2000` (days since 2000-01-01T00:00 UTC), by Zeile's conversion. */
  private toEcef(jd2000: number): void {
    const q = this.ctx.quirks;
    const gpsMinusUtc = q.ttMinusTaiTypo ? OSK37_GPS_MINUS_UTC : taiMinusUtc(MJD_2000 + jd2000, q.leapSecondTable1999) - TAI_MINUS_GPS;
    const options = (this.zeileOptions ??= zeileOptionsFor(q));
    zeileEciToEcef(jd2000, UT1_MINUS_UTC, gpsMinusUtc, this.scPositionECI, this.scVelocityECI, this.scPositionECEF, this.scVelocityECEF, options);
  }

  /**
   * totalMass at the end of this step, and its rate [kg/s] over the step: under `corrected` the
   * dry mass (scMass) plus what every MassOnBoard model (bottles, tank) holds now. The tank and
   * bottles have already taken this step (their names sort first), so the step starts from the
   * mass of the last call (`stepStartMass`).
   */
  private updateMass(dt: number): number {
    if (this.ctx.quirks.structureMassConstant) {
      this.totalMass = this.scMass;
      this.stepStartMass = this.scMass;
      return 0;
    }
    this.massHolders ??= this.ctx.models.filter(isMassOnBoard);
    let m = this.scMass;
    for (const h of this.massHolders) m += h.massOnBoard();
    const known = !Number.isNaN(this.previousTotalMass) && dt > 0;
    this.stepStartMass = known ? this.previousTotalMass : m;
    this.previousTotalMass = m;
    this.totalMass = m;
    return known ? (m - this.stepStartMass) / dt : 0;
  }

  /**
   * Unit thrust direction in ECI: OSK 3.7's displacement direction, or the engine's thrust
   * vector tVec[1..3] taken in the body frame that updateAttitude defines (x along v, y = x × r̂,
   * z = x × y), i.e. along the velocity for the engine's [F, 1, 0, 0].
   */
  private thrustDirection(r: ArrayLike<number>, v: ArrayLike<number>, out: number[]): number[] {
    if (this.ctx.quirks.thrustAlongDisplacement) {
      for (let i = 0; i < 3; i++) out[i] = this.thrustVecECI[i]!;
      return out;
    }
    const t = this.tVec;
    const tn = Math.hypot(t[1]!, t[2]!, t[3]!);
    const x = unitInto(v, this.xBody);
    const y = unitInto(crossInto(x, unitInto(r, this.unitR), this.yBody), this.yBody);
    const z = unitInto(crossInto(x, y, this.zBody), this.zBody);
    for (let i = 0; i < 3; i++) out[i] = tn > 0 ? (t[1]! * x[i]! + t[2]! * y[i]! + t[3]! * z[i]!) / tn : 0;
    for (let i = 0; i < 3; i++) this.thrustVecECI[i] = out[i]!;
    return out;
  }

  /**
   * Acceleration at a stage (r, v at stageTime with stageMass: fields, so no double crosses the
   * call): gravity of the linked field (or the subscribed one) plus F/m along the thrust direction.
   */
  private stageAcceleration(r: ArrayLike<number>, v: ArrayLike<number>, out: number[]): void {
    const mass = this.stageMass;
    this.gravityField ??= this.ctx.models.find(isGravityField) ?? null;
    const g = this.gravityField ? this.gravityField.gravityAccelerationEci(r, this.stageTime, this.stageG) : this.subscribedGravity(this.stageG);
    const f = this.thrustMag === 0.0 || !(mass > 0) ? 0 : this.thrustMag / mass;
    const dir = f === 0 ? null : this.thrustDirection(r, v, this.thrustDir);
    for (let i = 0; i < 3; i++) out[i] = g[i]! + (dir ? dir[i]! * f : 0);
  }

  private subscribedGravity(out: number[]): number[] {
    const g = this.gravityAccel;
    for (let i = 0; i < 3; i++) out[i] = g[i + 1]! * g[0]!;
    return out;
  }

  /** Classical 4th-order Runge-Kutta over the step (manual §11.13), thrust held, the mass falling linearly from its value at the step's start. */
  private rk4Step(time: number, dt: number, massRate: number): void {
    const r = this.scPositionECI;
    const v = this.scVelocityECI;
    const { stageR: sr, stageV: sv, kr, kv } = this;
    const m0 = this.stepStartMass;
    for (let s = 0; s < 4; s++) {
      const h = RK4_FRACTIONS[s]! * dt;
      for (let i = 0; i < 3; i++) {
        sr[i] = s === 0 ? r[i]! : r[i]! + h * kr[s - 1]![i]!;
        sv[i] = s === 0 ? v[i]! : v[i]! + h * kv[s - 1]![i]!;
      }
      for (let i = 0; i < 3; i++) kr[s]![i] = sv[i]!;
      this.stageTime = time + h;
      this.stageMass = m0 + massRate * h;
      this.stageAcceleration(sr, sv, kv[s]!);
    }
    for (let i = 0; i < 3; i++) {
      r[i] = r[i]! + (dt / 6) * (kr[0]![i]! + 2 * kr[1]![i]! + 2 * kr[2]![i]! + kr[3]![i]!);
      v[i] = v[i]! + (dt / 6) * (kv[0]![i]! + 2 * kv[1]![i]! + 2 * kv[2]![i]! + kv[3]![i]!);
    }
  }

  private publishState(jd2000: number): void {
    this.toEcef(jd2000);
    const r = this.scPositionECI;
    const v = this.scVelocityECI;
    const re = this.scPositionECEF;
    const ve = this.scVelocityECEF;
    this.scVelocityX = v[0]!;
    this.scVelocityY = v[1]!;
    this.scVelocityZ = v[2]!;
    this.scPositionX = r[0]!;
    this.scPositionY = r[1]!;
    this.scPositionZ = r[2]!;
    this.scPosX_ECEF = re[0]!;
    this.scPosY_ECEF = re[1]!;
    this.scPosZ_ECEF = re[2]!;
    this.scVelX_ECEF = ve[0]!;
    this.scVelY_ECEF = ve[1]!;
    this.scVelZ_ECEF = ve[2]!;
    const lla = bowringLatLonAlt(re[0]!, re[1]!, re[2]!, this.scPositionLatLonAlt, this.ctx.quirks.truncatedEccentricity ? OSK37_WGS84_E : WGS84_E);
    this.scPosLat = lla[0]!;
    this.scPosLon = lla[1]!;
    this.scPosAlt = lla[2]!;
  }

  /**
   * Body x along v, y = x × r̂, z = x × y (nadir for a circular orbit); the DCM has them as
   * columns and becomes a JAT quaternion (no branch for trace ≤ −1, as in JAT).
   */
  private updateAttitude(): void {
    const x = unitInto(this.scVelocityECI, this.xBody);
    const rHat = unitInto(this.scPositionECI, this.unitR);
    const y = unitInto(crossInto(x, rHat, this.yBody), this.yBody);
    const z = unitInto(crossInto(x, y, this.zBody), this.zBody);
    const m = this.DCM_ECI2BODY;
    for (let i = 0; i < 3; i++) {
      m[i]![0] = x[i]!;
      m[i]![1] = y[i]!;
      m[i]![2] = z[i]!;
    }
    const q = this.quaternionInComponent;
    q[3] = 0.5 * Math.sqrt(1.0 + m[0]![0]! + m[1]![1]! + m[2]![2]!);
    const four = 4.0 * q[3]!;
    q[0] = (m[2]![1]! - m[1]![2]!) / four;
    q[1] = (m[0]![2]! - m[2]![0]!) / four;
    q[2] = (m[1]![0]! - m[0]![1]!) / four;

    // Celestia wants km and the scalar first.
    this.xPosition = this.scPositionECI[0]! / 1000.0;
    this.yPosition = this.scPositionECI[1]! / 1000.0;
    this.zPosition = this.scPositionECI[2]! / 1000.0;
    this.wQuat = q[3]!;
    this.xQuat = q[0]!;
    this.yQuat = q[1]!;
    this.zQuat = q[2]!;
  }
}

function zeileOptionsFor(q: ModelContext['quirks']): ZeileOptions {
  const pi = q.truncatedPi ? undefined : Math.PI;
  const apparent = !q.ecefByMeanSiderealTime;
  return q.ttMinusTaiTypo ? { pi, apparent } : { ttMinusTai: TT_MINUS_TAI, pi, apparent };
}
