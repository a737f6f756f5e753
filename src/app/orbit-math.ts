/**
 * Earth orientation and attitude for the 3D view. Frames: ECI is OSK's inertial frame (x to the
 * vernal equinox, z to the north pole), ECEF rotates with the Earth by GMST about z. Times are
 * ms since the Unix epoch (UTC); angles in radians; positions in m.
 */

const UNIX_J2000_S = 946684800;
const OMEGA_EARTH = 7.2921158553e-5;

/** Greenwich mean sidereal time, with OSK's formula (ScStructure's eci2ecef, ΔUT1 = 0). */
export function gmst(timeMs: number): number {
  return 1.74476716333061 + OMEGA_EARTH * (timeMs / 1000 - UNIX_J2000_S);
}

/** Unit vector from the Earth to the Sun in ECI (low-precision solar theory, ~0.01°). */
export function sunDirection(timeMs: number): [number, number, number] {
  const n = (timeMs / 1000 - UNIX_J2000_S) / 86400 - 0.5;
  const rad = Math.PI / 180;
  const L = 280.46 + 0.9856474 * n;
  const g = (357.528 + 0.9856003 * n) * rad;
  const lambda = (L + 1.915 * Math.sin(g) + 0.02 * Math.sin(2 * g)) * rad;
  const eps = (23.439 - 4e-7 * n) * rad;
  return [Math.cos(lambda), Math.cos(eps) * Math.sin(lambda), Math.sin(eps) * Math.sin(lambda)];
}

/**
 * The body-to-ECI attitude quaternion [x, y, z, w] built as OSK's ScStructure builds it: body x
 * along the velocity, y = x × r̂, z = x × y. Used when the attitude is not in the data (result
 * tables log position and velocity, not the quaternion).
 */
export function attitudeFromState(r: readonly number[], v: readonly number[]): [number, number, number, number] {
  const x = unit(v);
  const y = unit(cross(x, unit(r)));
  const z = unit(cross(x, y));
  // DCM columns are the body axes: M[i][j] = axis_j[i].
  const m = (i: number, j: number) => [x, y, z][j]![i]!;
  const trace = m(0, 0) + m(1, 1) + m(2, 2);
  if (trace > -0.999) {
    const w = 0.5 * Math.sqrt(1 + trace);
    return [(m(2, 1) - m(1, 2)) / (4 * w), (m(0, 2) - m(2, 0)) / (4 * w), (m(1, 0) - m(0, 1)) / (4 * w), w];
  }
  // A half-turn (OSK divides by ~0 here): take the axis from the largest diagonal element.
  const k = m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2) ? 0 : m(1, 1) >= m(2, 2) ? 1 : 2;
  const q = [0, 0, 0];
  q[k] = 0.5 * Math.sqrt(1 + 2 * m(k, k) - trace);
  for (let j = 0; j < 3; j++) if (j !== k) q[j] = (m(j, k) + m(k, j)) / (4 * q[k]!);
  const a = (k + 1) % 3;
  const b = (k + 2) % 3;
  return [q[0]!, q[1]!, q[2]!, (m(b, a) - m(a, b)) / (4 * q[k]!)];
}

function cross(a: readonly number[], b: readonly number[]): number[] {
  return [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
}

function unit(a: readonly number[]): number[] {
  const n = Math.hypot(a[0]!, a[1]!, a[2]!) || 1;
  return [a[0]! / n, a[1]! / n, a[2]! / n];
}
