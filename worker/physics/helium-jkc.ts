/**
 * Joule-Kelvin coefficient of helium as OSK 3.7 computes it (sim/HeliumJKC and the interpolation
 * repeated in HPBottleT1 and PRegT1; Java HeliumJKC): a quartic in T per pressure node, nodes every
 * 40 bar from 0 to 320 bar, linear in p between two nodes.
 */
import type { SimLog } from '../kernel/log.js';

/** KOEFF[power][pressure node]; node j sits at 40·j bar. */
const KOEFF: readonly (readonly number[])[] = [
  [2.423013e-2, 2.392126e-2, 2.398876e-2, 2.52027e-2, 2.554027e-2, 2.616685e-2, 2.680521e-2, 2.769804e-2, 2.786347e-2],
  [3.354024e-4, 3.46115e-4, 3.504475e-4, 3.36523e-4, 3.367276e-4, 3.32186e-4, 3.271426e-4, 3.175929e-4, 3.205922e-4],
  [-1.263466e-6, -1.3317e-6, -1.365671e-6, -1.304549e-6, -1.317771e-6, -1.306084e-6, -1.290667e-6, -1.250196e-6, -1.278945e-6],
  [2.31579e-9, 2.473935e-9, 2.55962e-9, 2.446718e-9, 2.490386e-9, 2.481965e-9, 2.464073e-9, 2.391366e-9, 2.469772e-9],
  [-1.661793e-12, -1.785971e-12, -1.857724e-12, -1.785917e-12, -1.828192e-12, -1.832863e-12, -1.829817e-12, -1.785697e-12, -1.854994e-12],
];

const POWERS = 5;
const NODES = 9;
/** Spacing of the pressure nodes [bar] (the manual's 1/20/40... bar nodes are not what the code uses). */
const NODE_STEP_BAR = 40;

export const JKC_INDEX_WARNING = 'Indices out of bounds in JKCParams';

/**
 * One table coefficient. OSK 3.7 behaviour, kept in both profiles: node 0 counts as out of range (the valid test is j > 0),
 * so every use of the 0-40 bar interval logs a warning; the clamped value is still returned.
 */
export function jkcParam(i: number, j: number, log?: SimLog): number {
  if (i >= 0 && i < POWERS && j > 0 && j < NODES) return KOEFF[i]![j]!;
  const ci = i >= POWERS ? POWERS - 1 : i < 0 ? 0 : i;
  const cj = j >= NODES ? NODES - 1 : j < 0 ? 0 : j;
  log?.warnOnce(JKC_INDEX_WARNING, 'HeliumJKC');
  return KOEFF[ci]![cj]!;
}

/** Java `(int)` of a double: truncation toward zero, NaN → 0, saturating. */
export function javaInt(x: number): number {
  if (Number.isNaN(x)) return 0;
  if (x >= 2147483647) return 2147483647;
  if (x <= -2147483648) return -2147483648;
  return Math.trunc(x);
}

/** T^0 … T^4 of the current call (Math.pow, as the reference), shared by its two pressure nodes. */
const T_POWERS = new Float64Array(POWERS);

/**
 * Joule-Kelvin coefficient [K/bar] at p [bar] and T [K], with the reference's sign: negative
 * (the table holds the positive cooling-on-expansion value, and the models negate it).
 * Above 320 bar the last interval is extrapolated.
 */
export function jouleKelvinCoefficient(pBar: number, tK: number, log?: SimLog): number {
  JKC_IO[0] = pBar;
  JKC_IO[1] = tK;
  jouleKelvinStored(log);
  return JKC_IO[0]!;
}

/**
 * p [bar] and T [K] in, the coefficient out (JKC_IO[0]). The wrapper above is small enough for V8
 * to inline, so that no double crosses the call of the body (which would box each one); hot callers
 * write JKC_IO and call the body themselves, which holds even where V8 chose not to inline it.
 */
export const JKC_IO = new Float64Array(2);

export function jouleKelvinStored(log: SimLog | undefined): void {
  const pBar = JKC_IO[0]!;
  const tK = JKC_IO[1]!;
  const node = javaInt(pBar / NODE_STEP_BAR + 1);
  const lo = node <= NODES - 1 ? node - 1 : NODES - 2;
  // det.pow(T, i) for i = 0…4 is fdlibm's exact 1, T, T·T, T·T·T, (T·T)·(T·T) (det-math.ts)
  T_POWERS[0] = 1;
  T_POWERS[1] = tK;
  T_POWERS[2] = tK * tK;
  T_POWERS[3] = tK * tK * tK;
  T_POWERS[4] = tK * tK * (tK * tK);
  // Σ_i KOEFF[i][j]·T^i of the two nodes, each summed from i = 0 as the reference does.
  let p1 = 0;
  let p2 = 0;
  // jkcParam only off the table's valid nodes (it warns there): a call returns its double boxed.
  const direct = lo > 0 && lo + 1 < NODES;
  for (let i = 0; i < POWERS; i++) p1 = p1 + (direct ? KOEFF[i]![lo]! : jkcParam(i, lo, log)) * T_POWERS[i]!;
  for (let i = 0; i < POWERS; i++) p2 = p2 + (direct ? KOEFF[i]![lo + 1]! : jkcParam(i, lo + 1, log)) * T_POWERS[i]!;
  const jkc = p1 + ((p2 - p1) * (pBar - (node - 1) * NODE_STEP_BAR)) / NODE_STEP_BAR;
  JKC_IO[0] = jkc * -1.0;
}
