/**
 * Geodetic latitude, longitude and height from ECEF with Bowring's non-iterative formula
 * (Fichter/Grimm, Flugmechanik 2009), as Java ScStructure.getPositionEllipsoidLatLonAlt.
 * The Math.pow calls mirror the Java so results match it to the last bit where the libraries agree.
 */
import * as det from './det-math.js';

/** WGS-84 semi-major axis [m]. */
export const WGS84_A = 6378137.0;
/** WGS-84 first eccentricity, and OSK 3.7's 8-digit cut of it (`quirks.truncatedEccentricity`). */
export const WGS84_E = 0.0818191908426;
export const OSK37_WGS84_E = 0.08181919;

/**
 * Writes [lat (rad), lon (rad), height above the ellipsoid (m)] into `out` and returns it.
 * Kept in both profiles: exactly on the polar axis (x = y = 0) the formula as coded returns −π/2
 * and height −N (cos(π/2) ≠ 0 makes the denominator slightly negative); a point of measure zero
 * that no orbit hits.
 */
export function bowringLatLonAlt(x: number, y: number, z: number, out: number[] = [0, 0, 0], e = OSK37_WGS84_E): number[] {
  const a = WGS84_A;
  // Java's Math.pow(v, 2.0) and (v, 3.0): fdlibm computes them as v·v and v·v·v, bit for bit (det-math.ts).
  const eSq = e * e;
  const b = a * Math.sqrt(1.0 - eSq);
  const ePrimeSq = (a * a - b * b) / (b * b);
  const p = Math.sqrt(x * x + y * y);
  const sc = det.IO;
  sc[0] = det.atan((z * a) / (p * b));
  det.sincos(sc);
  const sinTheta = sc[0]!;
  const cosTheta = sc[1]!;
  const lat = det.atan(
    (z + ePrimeSq * b * (sinTheta * sinTheta * sinTheta)) / (p - eSq * a * (cosTheta * cosTheta * cosTheta)),
  );
  sc[0] = lat;
  det.sincos(sc);
  const sinLat = sc[0]!;
  const n = a / Math.sqrt(1.0 - eSq * (sinLat * sinLat));
  out[0] = lat;
  out[1] = det.atan2(y, x);
  out[2] = p / sc[1]! - n;
  return out;
}
