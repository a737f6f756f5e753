/**
 * Whole-stage figures under `corrected` from the fixtures' input files: the default burn
 * (engine-on) against Tsiolkovsky, the propellant mass balance and a vis-viva hand calculation,
 * and the engine-off coast over a day. Shared by system.test.ts and the plot script.
 */
import { readFileSync } from 'node:fs';
import { loadSimulation, type Simulation } from '../../../worker/kernel/simulation.js';
import { SimLog, type LogMessage } from '../../../worker/kernel/log.js';
import { CORRECTED_PROFILE } from '../../../worker/kernel/profile.js';
import { accelerationEcef, fieldOf, potential } from '../reference/legendre-gravity.js';
import { EARTH_RATE, eciToEcef, mulVec } from '../reference/earth-rotation.js';
import { parseGrv } from '../../../worker/physics/grv-file.js';
import { JGM3_GRV } from '../../../worker/data/jgm3-grv.js';
import { cross, elementsOf, norm, specificEnergy } from '../reference/kepler.js';
import { MU } from './orbit.js';
import { isMassOnBoard } from '../../../worker/physics/model-links.js';

/** Standard gravity [m/s²] (the ISP's unit). */
const G0 = 9.80665;
const field = fieldOf(parseGrv(JGM3_GRV, 'JGM3.grv'), 8);

export function loadFixture(name: string, sets: readonly string[] = []): { sim: Simulation; warnings: LogMessage[] } {
  const file = `tests/fixtures/${name}/input.xml`;
  const log = new SimLog('warn');
  const warnings: LogMessage[] = [];
  log.addSink((m) => warnings.push(m));
  const sim = loadSimulation(readFileSync(file, 'utf8'), file, { profile: CORRECTED_PROFILE, log, sets });
  sim.start();
  return { sim, warnings };
}

const num = (sim: Simulation, i: string, v: string) => sim.read(i, v) as number;
const vec = (sim: Simulation, i: string, v: string) => [...(sim.read(i, v) as number[])];

/** 8×8 JGM-3 gravity in ECI at ECI position r and Unix time t (independent evaluator + astronomy-engine). */
function gravityEci(r: number[], t: number): number[] {
  const m = eciToEcef(t);
  const a = accelerationEcef(field, 8, 8, mulVec(m, r));
  return [0, 1, 2].map((i) => m[0]![i]! * a[0]! + m[1]![i]! * a[1]! + m[2]![i]! * a[2]!);
}

export interface BurnSample {
  t: number;
  mass: number;
  thrust: number;
  isp: number;
  engineFlow: number;
  tankFlow: number;
  alt: number;
}

/** The engine-on case for `seconds`: Tsiolkovsky, mass balance and the final orbit. */
export function burnFigures(seconds = 600) {
  const { sim, warnings } = loadFixture('engine-on');
  const dt = sim.time.stepSize / 1000;
  let r = vec(sim, '22_Structure', 'scPositionECI');
  let v = vec(sim, '22_Structure', 'scVelocityECI');
  let t = sim.time.getSimulatedMissionTimeAsDouble();
  const r0 = r;
  const v0 = v;
  // The vehicle before the first step: dry mass plus what bottles and tank hold (the structure
  // adds them up from its first step on).
  const m0 = num(sim, '22_Structure', 'scMass') + sim.system.models.filter(isMassOnBoard).reduce((s, m) => s + m.massOnBoard(), 0);
  let mass = m0;
  let dvThrust = 0;
  let dvTsiolkovsky = 0;
  let engineMass = 0;
  let tankMass = 0;
  let ispMassWeighted = 0;
  const samples: BurnSample[] = [];
  // The kernel's step is explicit: the flows solved at a row's time (the first at t = 0, the
  // ignition flow) are what the tank delivers and the engine burns over the next step, so the
  // masses sum the flow at the start of each step, paired with the Isp of the step it feeds.
  const flows = () => ({
    engine: num(sim, '20_Engine', 'mfin0') + num(sim, '20_Engine', 'mfin1'),
    tank: num(sim, '17_Tank', 'mfoutFuel') + num(sim, '17_Tank', 'mfoutOxidizer'),
  });
  for (let i = 0; i < Math.round(seconds / dt); i++) {
    const g0 = gravityEci(r, t);
    const { engine: engineFlow, tank: tankFlow } = flows();
    sim.step();
    const r1 = vec(sim, '22_Structure', 'scPositionECI');
    const v1 = vec(sim, '22_Structure', 'scVelocityECI');
    const t1 = sim.time.getSimulatedMissionTimeAsDouble();
    const g1 = gravityEci(r1, t1);
    // Velocity change not due to gravity (trapezoidal gravity over the step).
    dvThrust += Math.hypot(...[0, 1, 2].map((k) => v1[k]! - v[k]! - 0.5 * (g0[k]! + g1[k]!) * dt));
    const m1 = num(sim, '22_Structure', 'totalMass');
    const isp = num(sim, '20_Engine', 'ISP');
    const thrust = num(sim, '20_Engine', 'thrust');
    if (m1 < mass && thrust > 0) dvTsiolkovsky += isp * G0 * Math.log(mass / m1);
    ispMassWeighted += isp * engineFlow * dt;
    engineMass += engineFlow * dt;
    tankMass += tankFlow * dt;
    samples.push({ t: (i + 1) * dt, mass: m1, thrust, isp, engineFlow, tankFlow, alt: num(sim, '22_Structure', 'scPosAlt') });
    r = r1;
    v = v1;
    t = t1;
    mass = m1;
  }
  const structureMass = m0 - mass;
  // Hand calculation: Tsiolkovsky with the propellant that went through the engine and its
  // flow-weighted Isp, applied at once along v0, then vis-viva.
  const meanIsp = ispMassWeighted / engineMass;
  const dvHand = meanIsp * G0 * Math.log(m0 / (m0 - engineMass));
  const vHand = norm(v0) + dvHand;
  const energyHand = (vHand * vHand) / 2 - MU / norm(r0);
  const energyFinal = specificEnergy(r, v, MU);
  const hand = orbitOf(energyHand, norm(r0) * vHand, MU);
  const final = orbitOf(energyFinal, norm(cross(r, v)), MU);
  return {
    m0,
    m1: mass,
    dvThrust,
    dvTsiolkovsky,
    dvHand,
    meanIsp,
    engineMass,
    tankMass,
    structureMass,
    energyHand,
    energyFinal,
    hand,
    final,
    finalElements: elementsOf(r, v, MU),
    warnings: warnings.length,
    samples,
  };
}

/** Perigee and apogee radius [m] from energy and angular momentum (apogee Infinity on an escape). */
export function orbitOf(energy: number, h: number, mu: number) {
  const e = Math.sqrt(Math.max(0, 1 + (2 * energy * h * h) / (mu * mu)));
  const p = (h * h) / mu;
  return { e, perigee: p / (1 + e), apogee: e < 1 ? p / (1 - e) : Infinity, escape: energy >= 0 };
}

/**
 * Jacobi integral of motion in a rigidly rotating field: ½|v|² − ω·(r × v) − U(r_ECEF), all
 * ECI, with the 8×8 JGM-3 potential. Conserved by the exact motion (to the slow precession).
 */
export function jacobi(r: number[], v: number[], t: number): number {
  const m = eciToEcef(t);
  const h = cross(r, v);
  const wDotH = EARTH_RATE * (m[2]![0]! * h[0] + m[2]![1]! * h[1] + m[2]![2]! * h[2]);
  return 0.5 * (v[0]! ** 2 + v[1]! ** 2 + v[2]! ** 2) - wDotH - potential(field, 8, 8, mulVec(m, r));
}

/** The engine-off case for `seconds` (default one day): Jacobi integral, altitude band, NaN and warnings. */
export function coastDayFigures(seconds = 86400, every = 30) {
  const { sim, warnings } = loadFixture('engine-off-2012');
  const dt = sim.time.stepSize / 1000;
  const j0 = jacobi(vec(sim, '22_Structure', 'scPositionECI'), vec(sim, '22_Structure', 'scVelocityECI'), sim.time.getSimulatedMissionTimeAsDouble());
  let energyDrift = 0;
  let nonFinite = 0;
  const alt: { t: number; alt: number }[] = [];
  const steps = Math.round(seconds / dt);
  const firstOrbit: number[] = [];
  const lastOrbit: number[] = [];
  for (let i = 1; i <= steps; i++) {
    sim.step();
    if (i % every !== 0 && i !== steps) continue;
    const r = vec(sim, '22_Structure', 'scPositionECI');
    const v = vec(sim, '22_Structure', 'scVelocityECI');
    const a = num(sim, '22_Structure', 'scPosAlt');
    if (![...r, ...v, a].every(Number.isFinite)) nonFinite++;
    energyDrift = Math.max(energyDrift, Math.abs(jacobi(r, v, sim.time.getSimulatedMissionTimeAsDouble()) / j0 - 1));
    alt.push({ t: i * dt, alt: a });
    if (i * dt <= 6000) firstOrbit.push(a);
    if (i * dt >= seconds - 6000) lastOrbit.push(a);
  }
  const band = (xs: number[]) => ({ min: Math.min(...xs), max: Math.max(...xs) });
  return { energyDrift, nonFinite, warnings: warnings.map((w) => w.text), firstOrbit: band(firstOrbit), lastOrbit: band(lastOrbit), alt, steps };
}

/** The fuel compartment's gas (helium only, manual §11.8.3): mass, volume, pressure, temperature. */
function fuelGas(sim: Simulation) {
  const y = vec(sim, '17_Tank', 'YK');
  // The surfaces the gas exchanges heat with: the liquid (12) and the four wall pieces (14–17).
  const surfaces = [y[12]!, y[14]!, y[15]!, y[16]!, y[17]!];
  return { m: y[10]!, v: y[13]!, p: y[9]!, t: y[11]!, hottest: Math.max(...surfaces), coldest: Math.min(...surfaces) };
}

/** Helium's isentropic exponent cp/cv (the models' CP_HELIUM/CV_HELIUM). */
const GAMMA_HELIUM = 5223.2 / 3146.5;

/** Regulator outlets (12_PReg, 15_PReg) fixed at `bar`: below the tank's 18.8 bar the supply is closed. */
export const closedSupply = (bar: number): string[] =>
  ['12_PReg', '15_PReg'].flatMap((m) => [`${m}.pcoeff[0]=${bar}`, `${m}.pcoeff[1]=0`, `${m}.pcoeff[2]=0`, `${m}.pcoeff[3]=0`]);

/**
 * The burn with extra settings `sets`, watching the tank's blowdown flag (TankT1 BDFLAG) and its
 * fuel gas (pure helium, manual §11.8.3). From the first entry into blowdown, while the helium
 * mass stays constant (a closed volume), p and T must lie between the adiabatic path
 * (p·V^γ = const, eq. 11.48 without Q̇) and the isothermal one; eq. 11.48's wall heat can at most
 * bring the gas to the hottest surface it touches (liquid, wall pieces), so the isothermal bound
 * is taken at max(T0, hottest surface so far) — and the adiabatic one lowered to the coldest
 * surface should that be colder. While the flag is set the helium mass must not change at all.
 */
export function blowdownFigures(sets: readonly string[], seconds = 300) {
  const { sim, warnings } = loadFixture('engine-on', sets);
  const dt = sim.time.stepSize / 1000;
  const tank = sim.system.models.find((m) => m.name === '17_Tank') as unknown as { BDFLAG: number };
  let start: ReturnType<typeof fuelGas> | undefined;
  let startTime = NaN;
  /** The pressurant bottle's pressure [Pa] when the tank enters blowdown. */
  let supplyAtStart = NaN;
  let closed = true;
  let leftBlowdown = 0;
  let heliumChangeInBlowdown = 0;
  let prev: ReturnType<typeof fuelGas> | undefined;
  let prevFlag = 0;
  const path: { t: number; vRatio: number; p: number; pIso: number; pAd: number; T: number; tAd: number; tIso: number }[] = [];
  let hottest = -Infinity;
  let coldest = Infinity;
  for (let i = 1; i <= Math.round(seconds / dt); i++) {
    sim.step();
    const g = fuelGas(sim);
    const flag = tank.BDFLAG;
    if (prevFlag === 1 && flag !== 1) leftBlowdown++;
    if (flag === 1 && prevFlag === 1 && prev) heliumChangeInBlowdown = Math.max(heliumChangeInBlowdown, Math.abs(g.m / prev.m - 1));
    if (flag === 1 && !start) {
      start = g;
      startTime = i * dt;
      supplyAtStart = num(sim, '00_HPBottle', 'ptotal');
    }
    if (start && closed && flag === 1 && Math.abs(g.m / start.m - 1) < 1e-9) {
      const ratio = start.v / g.v;
      hottest = Math.max(hottest, start.t, g.hottest);
      coldest = Math.min(coldest, g.coldest);
      const tAd = Math.min(start.t * ratio ** (GAMMA_HELIUM - 1), coldest);
      path.push({ t: i * dt, vRatio: g.v / start.v, p: g.p, pIso: ((start.p * ratio) / start.t) * hottest, pAd: ((start.p * ratio) / start.t) * tAd, T: g.t, tAd, tIso: hottest });
    } else if (start) closed = false;
    prev = g;
    prevFlag = flag;
  }
  const last = path[path.length - 1];
  const slack = 1e-9;
  return {
    startTime,
    supplyAtStart,
    leftBlowdown,
    heliumChangeInBlowdown,
    closedSteps: path.length,
    expansion: last ? last.vRatio : 1,
    pressureInside: path.length > 0 && path.every((s) => s.p <= s.pIso * (1 + slack) && s.p >= s.pAd * (1 - slack)),
    temperatureInside: path.length > 0 && path.every((s) => s.T <= s.tIso * (1 + slack) && s.T >= s.tAd * (1 - slack)),
    path,
    warnings: warnings.map((w) => w.text),
  };
}
