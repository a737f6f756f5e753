/**
 * The simple Earth atmosphere the OSK 3.7 Engine uses: NASA Glenn's "atmosmet" curve fits
 * (https://www.grc.nasa.gov/WWW/K-12/airplane/atmosmet.html), three layers, metric units.
 */

import { javaPow } from './java-pow.js';
import * as det from './det-math.js';

/** Ambient state in the Engine's units: temperature in °C, pressure in Pa, density in kg/m³. */
export interface AmbientState {
  Ta: number;
  pa: number;
  rhoa: number;
}

/** Specific gas constant of air in the NASA fit [J/(kg·K)]. */
const R_AIR = 286.9;
const CELSIUS_TO_KELVIN = 273.15;
/** Top of the troposphere fit and start of the upper-stratosphere fit [m]. */
const TROPOPAUSE = 11000;
const UPPER_STRATOSPHERE = 25000;

/** Lower-stratosphere pressure constant [kPa] of the NASA page, and OSK 3.7's typo of it. */
export const LOWER_STRATOSPHERE_P0_KPA = 22.65;
export const OSK37_LOWER_STRATOSPHERE_P0_KPA = 22.56; // `quirks.atmosphereStratosphere2256`

/**
 * Writes Ta, pa and rhoa for altitude `alt` [m] into `out`. Returns false, leaving `out`
 * untouched, only for an altitude that fits no layer (NaN): OSK's "negative altitude" branch,
 * which a real negative altitude never reaches (it falls into the troposphere fit).
 */
export function nasaAtmosphere(alt: number, out: AmbientState, osk37Constant: boolean): boolean {
  let ta: number;
  let pKpa: number;
  if (alt <= TROPOPAUSE) {
    ta = 15.04 - 0.00649 * alt;
    pKpa = 101.29 * javaPow((ta + CELSIUS_TO_KELVIN) / 288.08, 5.256);
  } else if (alt > TROPOPAUSE && alt < UPPER_STRATOSPHERE) {
    ta = -56.46;
    pKpa = (osk37Constant ? OSK37_LOWER_STRATOSPHERE_P0_KPA : LOWER_STRATOSPHERE_P0_KPA) * det.exp(1.73 - 0.000157 * alt);
  } else if (alt >= UPPER_STRATOSPHERE) {
    ta = -131.21 + 0.00299 * alt;
    pKpa = 2.488 * javaPow((ta + CELSIUS_TO_KELVIN) / 216.6, -11.388);
  } else {
    return false;
  }
  out.Ta = ta;
  out.pa = pKpa * 1000;
  out.rhoa = out.pa / (R_AIR * (ta + CELSIUS_TO_KELVIN));
  return true;
}
