/**
 * OSKGravityModel ("23_Environment"; Java OSKGravityModel): JGM-3 spherical-harmonics gravity at the
 * structure's ECI position, with JAT's Earth orientation for the step's start time. Publishes
 * gravAcceleration = [|g|, ĝx, ĝy, ĝz] (ECI), updated in place so subscribers that share the
 * array through the provider/subscriber table see each new value at once.
 */
import { defineModel, manipulatable, readable, STEP_OK } from '../../kernel/model.js';
import { JGM3_GRV } from '../../data/jgm3-grv.js';
import { parseGrv, type GrvFile } from '../../physics/grv-file.js';
import { JatGravityModel } from '../../physics/jat-gravity.js';
import { JatEarthRef, JatTime } from '../../physics/jat-earth-ref.js';
import { zeroMat3, type Mat3 } from '../../physics/mat3.js';
import type { GravityField } from '../../physics/model-links.js';
import * as det from '../../physics/det-math.js';

/** MJD of 1970-01-01T00:00Z: with it MJD_UTC is the mission time itself. */
export const UNIX_EPOCH_MJD = 40587;
/** Earth rotation rate [rad/s] (GMST rate, IERS): turns a cached ECI→ECEF matrix by the time since. */
const EARTH_ROTATION_RATE = (1.002737909350795 * 2 * Math.PI) / 86400;
/** A cached Earth orientation is turned, not recomputed, for times this close [s] (precession and nutation move < 1e-10 rad). */
const ORIENTATION_REUSE_S = 60;

let jgm3: GrvFile | undefined;
/** JGM3.grv, parsed once and shared by all instances (read-only). */
function jgm3Field(): GrvFile {
  return (jgm3 ??= parseGrv(JGM3_GRV, 'JGM3.grv'));
}

export class OSKGravityModel extends defineModel({
  className: 'org.opensimkit.models.environment.OSKGravityModel',
  type: 'OSKGravity1',
  solver: { name: 'none', maxStep: 10.0, minStep: 0.001 },
  lists: ['timeStep'],
  summary: 'JGM-3 spherical-harmonics gravity (JAT) at the structure position',
  ports: {},
  variables: {
    order: manipulatable.int('Order of the spherical-harmonics expansion'),
    degree: manipulatable.int('Degree of the spherical-harmonics expansion'),
    scPositionECI: manipulatable.array(3, 'm', 'Spacecraft position in ECI, from the structure'),
    // Read under `quirks.gravityClockFromWallClock` only: JAT's Time() took the wall-clock date at
    // load (with the day of the week as the day of the month) as this origin; the reference tables
    // need 56114.54898148148. `corrected` always orients the Earth for the simulated date.
    timeOriginMJD: manipulatable.double('d', 'MJD (UTC) of mission time 0 (osk-3.7 physics only); the default (the Unix epoch) orients the Earth for the simulated date', {
      initial: UNIX_EPOCH_MJD,
    }),
    gravAcceleration: readable.array(4, 'm/s^2', 'Gravity [|g|, unit vector x, y, z] in ECI'),
  },
}) implements GravityField {
  /** JAT objects, named as the Java fields in the traces. */
  convertedMissionTime = new JatTime(UNIX_EPOCH_MJD);
  earthReference = new JatEarthRef(this.convertedMissionTime);
  gravityModel: JatGravityModel | null = null;
  eci2ECEFMatrix = zeroMat3();
  /** The last acceleration, as a unit vector after timeStep (JAT's array, divided in place). */
  gravityVector: number[] = [0, 0, 0];
  scPositionVector: number[] = [0, 0, 0];

  /** The Earth orientation of the structure's link (gravityAccelerationEci), cached by time. */
  private linkTime = new JatTime(UNIX_EPOCH_MJD);
  private linkEarth = new JatEarthRef(this.linkTime);
  private linkCachedAt = NaN;
  private linkCached = zeroMat3();
  private readonly linkTurned = zeroMat3();

  override init(): void {
    const q = this.ctx.quirks;
    const origin = q.gravityClockFromWallClock ? this.timeOriginMJD : UNIX_EPOCH_MJD;
    this.convertedMissionTime = new JatTime(origin, q.leapSecondTable1999);
    this.earthReference = new JatEarthRef(this.convertedMissionTime);
    this.linkTime = new JatTime(origin, q.leapSecondTable1999);
    this.linkEarth = new JatEarthRef(this.linkTime);
    this.linkCachedAt = NaN;
    // JAT's GravityModel(n_desired, m_desired): OSK 3.7 passes `order` as the degree argument.
    const [n, m] = q.gravityOrderAsDegree ? [this.order, this.degree] : [this.degree, this.order];
    try {
      this.gravityModel = new JatGravityModel(n, m, jgm3Field(), q.grvFileAddsOne);
    } catch (e) {
      throw new Error(`Model '${this.name}': JGM3.grv, ${(e as Error).message}`);
    }
    this.gravAcceleration.fill(0, 0, 4);
  }

  override timeStep(): number {
    const p = this.scPositionECI;
    // Before the first provider/subscriber copy the position is (0, 0, 0): no gravity yet.
    if (p[0] === 0 && p[1] === 0 && p[2] === 0) return STEP_OK;
    const model = this.gravityModel;
    if (!model) throw new Error(`Model '${this.name}': timeStep before init`);
    for (let i = 0; i < 3; i++) this.scPositionVector[i] = p[i]!;
    const t = this.ctx.time.getSimulatedMissionTimeAsDouble();
    let a: number[];
    if (this.ctx.quirks.gravityClockFromWallClock) {
      this.convertedMissionTime.update(t);
      this.eci2ECEFMatrix = this.earthReference.eci2ecef(this.convertedMissionTime);
      a = model.gravity(this.scPositionVector, this.eci2ECEFMatrix, this.gravityVector);
    } else {
      // The mission-time orientation the structure's link uses (cached, turned about the pole).
      a = this.gravityAccelerationEci(this.scPositionVector, t, this.gravityVector);
    }
    const mag = Math.sqrt(0.0 + a[0]! * a[0]! + a[1]! * a[1]! + a[2]! * a[2]!);
    for (let i = 0; i < 3; i++) a[i] = a[i]! / mag;
    const g = this.gravAcceleration;
    g[0] = mag;
    g[1] = a[0]!;
    g[2] = a[1]!;
    g[3] = a[2]!;
    return STEP_OK;
  }

  gravityAccelerationEci(r: ArrayLike<number>, missionTimeS: number, out: number[]): number[] {
    const model = this.gravityModel;
    if (!model) throw new Error(`Model '${this.name}': gravity requested before init`);
    if (!(Math.abs(missionTimeS - this.linkCachedAt) <= ORIENTATION_REUSE_S)) {
      this.linkTime.update(missionTimeS);
      this.linkCached = this.linkEarth.eci2ecef(this.linkTime);
      this.linkCachedAt = missionTimeS;
    }
    return model.gravity(r, turnedAboutZ(this.linkCached, EARTH_ROTATION_RATE * (missionTimeS - this.linkCachedAt), this.linkTurned), out);
  }
}

/** R3(angle)·m into out: the Earth-fixed frame turned further by `angle` about its z axis. */
function turnedAboutZ(m: Mat3, angle: number, out: Mat3): Mat3 {
  const sc = det.IO;
  sc[0] = angle;
  det.sincos(sc);
  const s = sc[0]!;
  const c = sc[1]!;
  for (let j = 0; j < 3; j++) {
    const x = m[0]![j]!;
    const y = m[1]![j]!;
    out[0]![j] = c * x + s * y;
    out[1]![j] = -s * x + c * y;
    out[2]![j] = m[2]![j]!;
  }
  return out;
}
