/**
 * Forced-convection heat transfer between a gas line wall and helium, shared by PipeT1, FilterT1
 * and PRegT1 (Java PipeT1.iterationStep): Gnielinski-type Nusselt number with Konakov's Ξ.
 */
import type { SimLog } from '../kernel/log.js';
import { CP_HELIUM, type HeliumProps } from './helium.js';
import * as det from './det-math.js';

/** The two switches of `Quirks` (worker/kernel/profile.ts) this correlation reads. */
export interface HeatTransferQuirks {
  readonly nusseltIntegerExponent: boolean;
  readonly laminarNoHeatTransfer: boolean;
}

/** Reynolds numbers above this are clamped (with an INFO log). */
export const RE_MAX = 2e6;
/** OSK's info line at each clamped Re. */
export const RE_CLAMPED = 'Re number exceeding upper limit';
/** Below this the flow counts as laminar for heat transfer ... */
export const RE_TURBULENT = 2300;
/**
 * ... and `quirks.laminarNoHeatTransfer` replaces Re by this value, which makes Nu (and the
 * transferred heat) zero.
 */
export const RE_NO_HEAT_TRANSFER = 1000;
/**
 * Laminar Nusselt number of fully developed pipe flow at constant wall temperature (VDI
 * Heat Atlas G1, Nu = 3.66), with the thermal entry-length term of Hausen's correlation.
 */
const NU_LAMINAR = 3.66;

/**
 * `quirks.nusseltIntegerExponent`: the exponent 2/3 of Pr and of d/l is Java integer division,
 * i.e. 0. So Pr^0 = 1, the denominator is 1 and the length factor is 2: Nu = (Ξ/8)·(Re − 1000)·Pr·2.
 */
export const NUSSELT_EXPONENT = Math.trunc(2 / 3);
/** The exponent of Gnielinski's correlation (VDI Heat Atlas G1). */
export const GNIELINSKI_EXPONENT = 2 / 3;
/** The exponents of the pows below, split once (det.powExponents). */
const Y_TWO_THIRDS = det.powExponents(GNIELINSKI_EXPONENT);
const Y_MINUS_TWO = det.powExponents(-2);

/**
 * Heat transfer coefficient α [W/(m²·K)] for flow at Reynolds number `re` through a duct of
 * diameter d and length l, with the gas properties `he`.
 */
export function gasWallAlpha(re: number, he: HeliumProps, d: number, l: number, log: SimLog, source: string | undefined, quirks: HeatTransferQuirks): number {
  ALPHA_IO[0] = re;
  ALPHA_IO[1] = d;
  ALPHA_IO[2] = l;
  ALPHA_IO[3] = lengthFactor(d, l);
  gasWallAlphaStored(he, log, source, quirks);
  return ALPHA_IO[0]!;
}

/** (d/l)^(2/3), Gnielinski's length term: a line computes it once for its geometry. */
export function lengthFactor(d: number, l: number): number {
  det.IO[0] = d / l;
  det.powWithStored(Y_TWO_THIRDS);
  return det.IO[0]!;
}

/**
 * Re, d, l and lengthFactor(d, l) in, α out (ALPHA_IO[0]). gasWallAlpha is small enough for V8
 * to inline and the body is not, so no double crosses the body's call (each would be boxed); hot
 * callers write ALPHA_IO and call the body themselves, which holds even where V8 chose not to
 * inline the wrapper.
 */
export const ALPHA_IO = new Float64Array(4);

export function gasWallAlphaStored(he: HeliumProps, log: SimLog, source: string | undefined, quirks: HeatTransferQuirks): void {
  const d = ALPHA_IO[1]!;
  const l = ALPHA_IO[2]!;
  const pr = (CP_HELIUM * he.eta) / he.lambda;
  // Re is clamped in ALPHA_IO itself: a local that is either a computed Re or a module constant
  // would be kept tagged by V8, boxing every Re.
  if (ALPHA_IO[0]! > RE_MAX) {
    log.info(RE_CLAMPED, source);
    ALPHA_IO[0] = RE_MAX;
  } else if (ALPHA_IO[0]! < RE_TURBULENT) {
    if (!quirks.laminarNoHeatTransfer) {
      // Hausen: Nu = 3.66 + 0.0668·Gz / (1 + 0.04·Gz^(2/3)), Gz = Re·Pr·d/l. At Re 2300 it meets the
      // turbulent correlation only roughly (there is no sharp transition in reality either).
      const gz = (Math.max(ALPHA_IO[0]!, 0) * pr * d) / l;
      det.IO[0] = gz;
      det.powWithStored(Y_TWO_THIRDS);
      const nu = NU_LAMINAR + (0.0668 * gz) / (1 + 0.04 * det.IO[0]!);
      ALPHA_IO[0] = (nu * he.lambda) / d;
      return;
    }
    ALPHA_IO[0] = RE_NO_HEAT_TRANSFER;
  }
  const r = ALPHA_IO[0]!;
  // det-math's bodies through its IO: V8 does not always inline the det.pow/det.log10 wrappers
  // here, and a call it does not inline boxes its doubles.
  const io = det.IO;
  io[0] = r;
  det.log10Stored();
  io[0] = 1.82 * io[0]! - 1.64;
  det.powWithStored(Y_MINUS_TWO);
  const xi = io[0]!;
  // pow(v, NUSSELT_EXPONENT) is 1 for every v
  let prPow = 1;
  let lengthPow = 1;
  if (!quirks.nusseltIntegerExponent) {
    io[0] = pr;
    det.powWithStored(Y_TWO_THIRDS);
    prPow = io[0]!;
    lengthPow = ALPHA_IO[3]!;
  }
  const nu = (((xi / 8) * (r - 1000) * pr) / (1 + 12.7 * Math.sqrt(xi / 8) * (prPow - 1))) * (1 + lengthPow);
  ALPHA_IO[0] = (nu * he.lambda) / d;
}

/**
 * Heat [W] a gas flow ṁ takes up from a wall of conductance αA at tWall: the exact solution
 * along the element, ṁ·cp·(tWall − tGas)·(1 − e^(−αA/(ṁ·cp))), which never carries the gas past
 * the wall temperature. With the laminar correlation (heat at any flow) the linear αA·ΔT would
 * overshoot at small flows, which OSK 3.7's zero heat below Re 2300 hid.
 */
export function heatToGas(alphaArea: number, tWall: number, tGas: number, mdot: number): number {
  const c = mdot * CP_HELIUM;
  return c > 0 ? c * (tWall - tGas) * -det.expm1(-alphaArea / c) : 0;
}

/** What marchWallHeat reads and writes of a gas line with wall segments. */
export interface WallMarch {
  readonly alfa: number;
  readonly innerDiameter: number;
  readonly length: number;
  readonly mfin: number;
  /** Wall temperature of each segment [K], in flow order. */
  readonly temperatures: ArrayLike<number>;
  /** Out: the heat flow into the gas of each segment [W]. */
  readonly qHFlow: number[];
  /** In: the gas temperature entering the first segment; out: leaving the last [K]. */
  tstatin: number;
}

/**
 * The gas marched through the wall segments in flow order: q[j] = heatToGas(αA/n, walls[j], t, ṁ),
 * then t + q[j]/(ṁ·cp) enters the next one. It takes the line itself: no double crosses the call
 * (a call that V8 does not inline boxes each one).
 */
export function marchWallHeat(line: WallMarch): void {
  const walls = line.temperatures;
  const q = line.qHFlow;
  const mdot = line.mfin;
  const alphaArea = (line.alfa * Math.PI * line.innerDiameter * line.length) / walls.length;
  // heatToGas segment by segment; its share 1 − e^(−αA/(ṁ·cp)) is the same for all of them
  const c = mdot * CP_HELIUM;
  const share = c > 0 ? -det.expm1(-alphaArea / c) : 0;
  let t = line.tstatin;
  for (let j = 0; j < walls.length; j++) {
    q[j] = c > 0 ? c * (walls[j]! - t) * share : 0;
    t = t + q[j]! / (mdot * CP_HELIUM);
  }
  line.tstatin = t;
}
