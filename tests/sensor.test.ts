/** The manual's user-model example: a TemperatureSensor inserted between 16_Pipe and 17_Tank. */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ROOT, runCli, tempDir } from './helpers/cli.js';

function table(file: string): { header: string[]; rows: string[][] } {
  const lines = readFileSync(file, 'utf8').split('\n');
  const end = lines.indexOf('', 8);
  return { header: lines[7]!.split('\t'), rows: lines.slice(8, end).map((l) => l.split('\t')) };
}

describe('TemperatureSensor (manual section 16)', () => {
  const dir = tempDir();
  const withSensor = join(dir, 'sensor.txt');
  const without = join(dir, 'default.txt');
  for (const [input, out] of [
    ['work/Rocket-Stage-Simulation_sensor.xml', withSensor],
    ['work/Rocket-Stage-Simulation.xml', without],
  ] as const) {
    const r = runCli([join(ROOT, input), out, '--steps', '100', '--quiet']);
    if (r.status !== 0) throw new Error(r.stderr);
  }
  const s = table(withSensor);
  const d = table(without);

  it('logs the gas temperature arriving at the oxidizer tank', () => {
    const col = s.header.indexOf('20_TEMPERATURESENSOR-TEMPERATURE');
    const pipe = s.header.indexOf('16_PIPE-TOUT');
    expect(col).toBeGreaterThan(0);
    expect(s.rows.length).toBe(12);
    for (const row of s.rows.slice(1)) expect(row[col]).toBe(row[pipe]);
    // The burn warms the pressurant line above the 300 K start.
    expect(Number(s.rows.at(-1)![col])).toBeGreaterThan(300);
  });

  it('changes nothing else: every other column equals the run without the sensor', () => {
    expect(s.header.slice(0, -1)).toEqual(d.header);
    expect(s.rows.map((r) => r.slice(0, -1))).toEqual(d.rows);
  });
});
