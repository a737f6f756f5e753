import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseResultTable } from '../src/app/result-table.js';

const fixture = (name: string) => readFileSync(new URL(`./fixtures/${name}`, import.meta.url), 'utf8');

describe('result-table reader', () => {
  it('reads an osk-sim table: columns, times, values; skips the 1970 row and the repeated end row', () => {
    const t = parseResultTable(fixture('engine-on/output.txt'), 'output.txt');
    expect(t.columns).toHaveLength(53);
    expect(t.columns.find((c) => c.header === '22_STRUCTURE-SCPOSLAT')).toEqual({ header: '22_STRUCTURE-SCPOSLAT', model: '22_STRUCTURE', variable: 'SCPOSLAT' });
    // 302 data rows: the 1970 row and the duplicate 23:05:00 end row leave 300.
    expect(t.times).toHaveLength(300);
    expect(t.times[0]).toBe(Date.UTC(2010, 2, 1, 22, 55, 2));
    expect(t.times[299]).toBe(Date.UTC(2010, 2, 1, 23, 5, 0));
    const thrust = t.columns.findIndex((c) => c.header === '20_ENGINE-THRUST');
    expect(t.values[thrust]![0]).toBeCloseTo(23000.78268, 5);
  });

  it('reads a Java OSK table (CRLF) the same way', () => {
    const t = parseResultTable(fixture('engine-off-2012/output-2012-original.txt'), 'java.txt');
    expect(t.columns.some((c) => c.variable === 'SCPOSLON')).toBe(true);
    expect(t.times.length).toBeGreaterThan(10);
    expect(t.values.every((v) => v.length === t.times.length)).toBe(true);
  });

  it('reads a whitespace-delimited table with a split "Mission Time" header', () => {
    const text = 'Result-table:\nMission Time A-X B-Y\n2010-03-01T22:55:02.000 1.5 NaN\n2010-03-01T22:55:04.000 2.5 Infinity\n\nEnd time: x\n';
    const t = parseResultTable(text, 'ws.txt');
    expect(t.columns.map((c) => c.header)).toEqual(['A-X', 'B-Y']);
    expect([...t.values[0]!]).toEqual([1.5, 2.5]);
    expect([...t.values[1]!]).toEqual([NaN, Infinity]);
  });

  it('names the file and line of a row that is not a table row', () => {
    expect(() => parseResultTable('<?xml version="1.0"?>\n<OpenSimKitConfigFile>\n', 'in.xml')).toThrow(/^in\.xml:2: /);
  });
});
