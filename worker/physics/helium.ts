/**
 * Helium properties as OSK 3.7 computes them (Java Helium.HELIUM; manual §11.1): viscosity from a
 * reduced-state correlation, compressibility from a temperature polynomial, density from
 * p = ρ·R·T·Z, conductivity from a zero-pressure value plus a density excess term.
 *
 * The operations follow the reference order so the results agree to the last bit where the
 * math library does.
 */
import * as det from './det-math.js';

export interface HeliumProps {
  /** Dynamic viscosity [Pa·s]. */
  eta: number;
  /** Kinematic viscosity [m²/s]. */
  nue: number;
  /** Compressibility factor [-]. */
  z: number;
  /** Density [kg/m³]. */
  rho: number;
  /** Thermal conductivity [W/(m·K)]. */
  lambda: number;
}

/**
 * A reusable result that remembers its inputs: models often ask again for the same state. The
 * caller sets pPa and tK and calls updateHelium; atPa and atK are the state the properties hold.
 */
export interface HeliumState extends HeliumProps {
  pPa: number;
  tK: number;
  atPa: number;
  atK: number;
}

export function heliumState(): HeliumState {
  return { eta: 0, nue: 0, z: 0, rho: 0, lambda: 0, pPa: NaN, tK: NaN, atPa: NaN, atK: NaN };
}

/** Specific gas constant of helium used throughout OSK [J/(kg·K)]. */
export const R_HELIUM = 2077;
/** Isochoric heat capacity of helium in Helium.java and the bottle [J/(kg·K)]. */
export const CV_HELIUM = 3146.5;
/** Isobaric heat capacity the gas-side models use [J/(kg·K)] (Helium.java has 5223.5, unused). */
export const CP_HELIUM = 5223.2;

const XI = 671741.8271;
const ROKR = 69.45;
const LR = 1.38;
const GAMMA = 323.4165875;
/** Constant subexpressions of HELIUM, computed once (the same doubles the formula yields). */
const FQ0_BASE = 1.22 * det.pow(LR, 0.15);
const LAMBDA_EXCESS_DIVISOR = GAMMA * det.pow(0.301, 5);
/** The bases of helium()'s pows: tred's log2 is shared by four exponents, pred's by three. */
const TRED = det.newPowBase();
const PRED = det.newPowBase();
/** Their constant exponents, split once; tred's four are evaluated together. */
const TRED_EXPONENTS = det.powExponents(0.618, -0.3286, -7.6351, 0.4489);
const TRED_POWS = new Float64Array(4);
const Y_FQ0 = det.powExponents(0.2498126);
/** pred's three exponents, evaluated together: 1.3088, then f and d, set each time. */
const PRED_EXPONENTS = new Float64Array(9);
PRED_EXPONENTS.set(det.powExponents(1.3088));
const PRED_POWS = new Float64Array(3);

/**
 * Real-gas factor of the compressibility Z = 1 + FAKTOR(T)·p[bar] (manual eqs. 11.4/11.5).
 * Shared with the bottle's pressure search.
 */
export function compressibilityFactor(tK: number): number {
  FACTOR_IO[0] = tK;
  compressibilityFactorStored();
  return FACTOR_IO[0]!;
}

/**
 * FACTOR_IO[0] = FAKTOR(FACTOR_IO[0]): the temperature comes in the array, so that no double
 * crosses the call from helium's properties (too large for V8 to inline every callee into).
 */
const FACTOR_IO = new Float64Array(1);

function compressibilityFactorStored(): void {
  const tK = FACTOR_IO[0]!;
  // pow(T, 2) and pow(T, 3) are T·T and T·T·T in fdlibm, bit for bit (det-math.ts)
  const f = 1.913688e-3 - 8.520942e-6 * tK + 1.358845e-8 * (tK * tK);
  FACTOR_IO[0] = f - 4.595341e-12 * (tK * tK * tK);
}

/** Helium properties at (p, T); with `out`, the result is written there (and reused if p, T repeat). */
export function helium(pPa: number, tK: number, out?: HeliumState): HeliumProps {
  const r = out ?? heliumState();
  r.pPa = pPa;
  r.tK = tK;
  updateHelium(r);
  return r;
}

/**
 * The properties at r.pPa, r.tK into r, unless r holds them already. The state comes in the
 * object, so no double crosses the call (a call V8 does not inline boxes each one): hot callers
 * set pPa and tK and call this rather than helium().
 */
export function updateHelium(r: HeliumState): void {
  const pPa = r.pPa;
  const tK = r.tK;
  // Object.is: −0 and +0 give different properties (the sign of ρ, of c below)
  if (Object.is(r.atPa, pPa) && Object.is(r.atK, tK)) return;
  r.atPa = pPa;
  r.atK = tK;
  const recent = RECENT;
  for (let i = 0; i < recent.length; i += RECENT_WIDTH) {
    if (Object.is(recent[i], pPa) && Object.is(recent[i + 1], tK)) {
      r.eta = recent[i + 2]!;
      r.nue = recent[i + 3]!;
      r.z = recent[i + 4]!;
      r.rho = recent[i + 5]!;
      r.lambda = recent[i + 6]!;
      return;
    }
  }
  heliumAtState(r);
  const i = recentNext;
  recentNext = (i + RECENT_WIDTH) % recent.length;
  recent[i] = pPa;
  recent[i + 1] = tK;
  recent[i + 2] = r.eta;
  recent[i + 3] = r.nue;
  recent[i + 4] = r.z;
  recent[i + 5] = r.rho;
  recent[i + 6] = r.lambda;
}

/**
 * The last RECENT_STATES evaluations, shared by every model: p, T, eta, nue, z, rho, lambda each.
 * Parallel lines see the same state (the stage's two bottles and their pipes: 4–5 of 27
 * evaluations a burn step), and the properties are a function of p and T alone.
 */
const RECENT_STATES = 4;
const RECENT_WIDTH = 7;
const RECENT = new Float64Array(RECENT_STATES * RECENT_WIDTH).fill(NaN);
let recentNext = 0;

/** The properties at r.pPa, r.tK into r. */
function heliumAtState(r: HeliumState): void {
  const pPa = r.pPa;
  const tK = r.tK;
  const pBar = pPa / 1e5;

  // det-math's bodies through its IO array: this function is too large for V8 to inline the
  // det.pow/det.exp wrappers, and a call it does not inline boxes every double it passes.
  const io = det.IO;

  // Zero-pressure viscosity.
  const pred = pBar / 2.27;
  const tred = tK / 5.19;
  TRED[0] = tred;
  det.setPowBase(TRED);
  det.powsFromBase(TRED, TRED_EXPONENTS, TRED_POWS);
  const tred0618 = TRED_POWS[0]!;
  io[0] = -0.449 * tred;
  det.expStored();
  let xi0 = 0.807 * tred0618 - 0.357 * io[0]!;
  xi0 = xi0 + 0.018;
  // pow(v, 2), (v, −1), (v, 4) below are fdlibm's exact shortcuts v·v, 1/v, (v·v)·(v·v) (det-math.ts)
  io[0] = (tred - 12) * (tred - 12);
  det.powWithStored(Y_FQ0);
  // Fortran SIGN(1, tred − 12): +1 from 0 on
  const fq0 = FQ0_BASE * (1 + 0.00385 * io[0]! * (tred - 12 >= 0 ? 1 : -1));
  const eta0 = (xi0 * fq0) / XI;

  // Pressure correction of the viscosity.
  io[0] = 5.1726 * TRED_POWS[1]!;
  det.expStored();
  const a = (0.001245 * io[0]!) / tred;
  const b = a * (1.6553 * tred - 1.2723);
  const c = 0.4489 / tred;
  io[0] = 2.231 * TRED_POWS[2]!;
  det.expStored();
  const d = (1.7368 * io[0]!) / tred;
  io[0] = -0.1853 * TRED_POWS[3]!;
  det.expStored();
  const f = 0.9425 * io[0]!;
  PRED[0] = pred;
  det.setPowBase(PRED);
  const pows = PRED_POWS;
  io[1] = f;
  const fGeneral = det.setPowExponent(PRED_EXPONENTS, 1);
  io[1] = d;
  if (fGeneral && det.setPowExponent(PRED_EXPONENTS, 2)) det.powsFromBase(PRED, PRED_EXPONENTS, pows);
  else {
    // f or d is one of pow's shortcut exponents: one by one
    for (let k = 0; k < 3; k++) {
      io[1] = k === 0 ? PRED_EXPONENTS[0]! : k === 1 ? f : d;
      det.powFromBase(PRED);
      pows[k] = io[0]!;
    }
  }
  const xi = xi0 * (1 + (a * pows[0]!) / (b * pows[1]! + 1 / (1 + c * pows[2]!)));
  io[0] = xi / xi0;
  det.logStored();
  const lnXi = io[0]!;
  const fq = 1 + (fq0 - 1) * (1 / (xi / xi0) - 0.007 * (lnXi * lnXi * (lnXi * lnXi)));
  r.eta = (xi * fq) / XI;

  FACTOR_IO[0] = tK;
  compressibilityFactorStored();
  r.z = 1.0 + FACTOR_IO[0]! * pBar;
  // p is rebuilt from bar as the reference does (pPa/1e5*1e5 need not equal pPa).
  r.rho = (pBar * 1e5) / (R_HELIUM * tK * r.z);

  const lambda0 = eta0 * 2.5 * CV_HELIUM * 0.99;
  const rhoRed = r.rho / ROKR;
  io[0] = 0.15 * rhoRed;
  det.expStored();
  r.lambda = lambda0 + (0.121 * (io[0]! - 1)) / LAMBDA_EXCESS_DIVISOR;

  r.nue = r.eta / r.rho;
}
