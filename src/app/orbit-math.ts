/**
 * The Sun for the 3D view's lighting and day/night terminator (the simulator has no Sun model;
 * the Earth's rotation comes from the worker, protocol.ts earthRotationAngle). ECI is OSK's
 * inertial frame (x to the vernal equinox, z to the north pole); times are ms since the Unix
 * epoch (UTC).
 */

const UNIX_J2000_S = 946684800;

/** Unit vector from the Earth to the Sun in ECI (low-precision solar theory, ~0.01°), into `out`. */
export function sunDirection(timeMs: number, out: [number, number, number] = [0, 0, 0]): [number, number, number] {
  const n = (timeMs / 1000 - UNIX_J2000_S) / 86400 - 0.5;
  const rad = Math.PI / 180;
  const L = 280.46 + 0.9856474 * n;
  const g = (357.528 + 0.9856003 * n) * rad;
  const lambda = (L + 1.915 * Math.sin(g) + 0.02 * Math.sin(2 * g)) * rad;
  const eps = (23.439 - 4e-7 * n) * rad;
  out[0] = Math.cos(lambda);
  out[1] = Math.cos(eps) * Math.sin(lambda);
  out[2] = Math.sin(eps) * Math.sin(lambda);
  return out;
}
