/**
 * Mission clock, registered as the instance "timeHandler" (OSK's TimeHandler).
 * Times are integer milliseconds since the Unix epoch (Java longs; exact in a double).
 */
import type { VariableSpec } from './model.js';

export const TIME_HANDLER_VARIABLES: Readonly<Record<string, VariableSpec>> = {
  simulatedMissionTimeString: { type: 'String', access: 'manipulatable' },
  interval: { type: 'long', access: 'manipulatable', unit: 'ms' },
  stepSize: { type: 'long', access: 'manipulatable', unit: 'ms' },
  simulatedMissionTime: { type: 'long', access: 'readable', unit: 'ms' },
  systemTime: { type: 'long', access: 'readable', unit: 'ms' },
  integrationSteps: { type: 'long', access: 'readable' },
};

export const TIME_HANDLER_CLASS = 'org.opensimkit.TimeHandler';

export class TimeHandler {
  readonly name = 'timeHandler';
  simulatedMissionTimeString = '010-03-01T22:55:00.000+0000';
  interval = 0;
  stepSize = 0;
  /** Readables: OSK keeps them 0 until the first update(); the first table row shows 1970. */
  simulatedMissionTime = 0;
  systemTime = 0;
  integrationSteps = 0;

  private simTimeMs = 0;
  private sysTimeMs = 0;
  private ticks = 0;
  private celestiaSecond = NaN;
  private celestiaText = '';
  private celestiaMinute = NaN;
  private celestiaPrefix = '';

  /** Parses the mission start time (`yyyy-MM-ddTHH:mm:ss.SSS+HHMM`); throws on a bad string. */
  init(): void {
    this.sysTimeMs = 0;
    this.ticks = 0;
    this.simTimeMs = parseMissionTime(this.simulatedMissionTimeString);
  }

  /** Start-of-step mission time in ms; models that ask the clock directly see this value. */
  getSimulatedMissionTime(): number {
    return this.simTimeMs;
  }
  getSimulatedMissionTimeAsDouble(): number {
    return this.simTimeMs / 1000;
  }
  getStepSizeAsDouble(): number {
    return this.stepSize / 1000;
  }
  getSimulatorTicks(): number {
    return this.ticks;
  }
  /**
   * `yyyy, MM, dd, HH, mm, ss` in UTC, the format Celestia's Lua hook reads. The structure asks
   * every step: the text up to the minutes is made once a minute, the seconds come from a table.
   */
  getCelestiaUTCJulian2000(): string {
    const second = Math.floor(this.simTimeMs / 1000);
    if (second !== this.celestiaSecond) {
      const minute = Math.floor(second / 60);
      if (minute !== this.celestiaMinute) {
        const d = new Date(minute * 60000);
        const p = (n: number) => String(n).padStart(2, '0');
        this.celestiaPrefix = `${String(d.getUTCFullYear()).padStart(4, '0')}, ${p(d.getUTCMonth() + 1)}, ${p(d.getUTCDate())}, ${p(d.getUTCHours())}, ${p(d.getUTCMinutes())}, `;
        this.celestiaMinute = minute;
      }
      this.celestiaText = this.celestiaPrefix + TWO_DIGITS[second - minute * 60]!;
      this.celestiaSecond = second;
    }
    return this.celestiaText;
  }

  /** The readables show the start time before the first step (OSK 3.7 leaves them at 0, i.e. 1970). */
  publishStartTime(): void {
    this.simulatedMissionTime = this.simTimeMs;
  }

  update(): void {
    this.ticks++;
    this.simTimeMs += this.stepSize;
    this.sysTimeMs += this.interval;
    this.integrationSteps = this.ticks;
    this.simulatedMissionTime = this.simTimeMs;
    this.systemTime = this.sysTimeMs;
  }
}

const TWO_DIGITS = Array.from({ length: 60 }, (_, i) => String(i).padStart(2, '0'));

const MISSION_TIME = /^\s*(\d{1,4})-(\d{1,2})-(\d{1,2})T(\d{1,2}):(\d{1,2}):(\d{1,2})\.(\d{1,3})\s*(?:([+-])(\d{2}):?(\d{2})|Z)?\s*$/;

/**
 * Parses OSK's `yyyy-MM-dd'T'HH:mm:ss.SSSZ`. Like Java's lenient SimpleDateFormat, out-of-range
 * fields roll over (month 13 = January of the next year). A missing offset means UTC.
 */
export function parseMissionTime(text: string): number {
  const m = MISSION_TIME.exec(text);
  if (!m) {
    throw new Error(`Unparseable mission time "${text}" (expected yyyy-MM-ddTHH:mm:ss.SSS+0000)`);
  }
  const n = (i: number) => Number(m[i]);
  let ms = Date.UTC(0, n(2) - 1, n(3), n(4), n(5), n(6), n(7));
  // Date.UTC maps years 0..99 to 1900..1999; set the year explicitly.
  const d = new Date(ms);
  d.setUTCFullYear(n(1) + d.getUTCFullYear() - 1900);
  ms = d.getTime();
  if (m[8]) {
    const offsetMin = (n(9) * 60 + n(10)) * (m[8] === '-' ? -1 : 1);
    ms -= offsetMin * 60000;
  }
  return ms;
}
