import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { TableWriter, type TableColumn, type TableWriterOptions } from '../worker/kernel/table-writer.js';
import type { JavaType, JavaValue } from '../worker/kernel/java-format.js';
import { loadTrace, type Trace, type TraceCase } from './helpers/trace.js';

const fixture = (path: string) => readFileSync(fileURLToPath(new URL(`./fixtures/${path}`, import.meta.url)), 'utf8');

interface LogEntry {
  readonly model: string;
  readonly variable: string;
  readonly header?: string;
  readonly format?: string;
}

/** The logOutput section of a reference input (comments removed), enough for these tests. */
function logOutputOf(xml: string): { factor: number; delimiter: string; entries: LogEntry[] } {
  const text = xml.replace(/<!--[\s\S]*?-->/g, '');
  const section = /<logOutput\b([^>]*)>([\s\S]*?)<\/logOutput>/.exec(text)!;
  const attrs = (s: string) => Object.fromEntries([...s.matchAll(/(\w+)="([^"]*)"/g)].map((m) => [m[1]!, m[2]!]));
  const top = attrs(section[1]!);
  const entries = [...section[2]!.matchAll(/<entry\b([^>]*?)\/>/g)].map((m) => attrs(m[1]!) as unknown as LogEntry);
  return { factor: Number(top.factor), delimiter: top.delimiter!, entries };
}

const JAVA_TYPES: Record<string, JavaType> = { double: 'double', int: 'int', long: 'long', boolean: 'boolean', 'java.lang.String': 'String' };

function traceValue(trace: Trace, point: string, model: string, variable: string): { type: JavaType; value: JavaValue } {
  const row = trace.get(point)!.get(model)!.get(variable)!;
  const type = JAVA_TYPES[row.type]!;
  const v = row.value;
  return { type, value: type === 'String' ? (v === 'null' ? null : v) : type === 'boolean' ? v === 'true' : Number(v) };
}

const wallClock = (line: string) => Date.parse(line.slice(line.indexOf(': ') + 2) + 'Z');

/**
 * Runs the writer over a reference case, reading the traced values at each traced step, and
 * returns the reference lines and ours; rows of untraced steps come back as null.
 */
function replay(which: string, traceCase: TraceCase, steps: number): { ref: string[]; ours: (string | null)[] } {
  const ref = fixture(`${which}/output.txt`).split('\n');
  const { factor, delimiter, entries } = logOutputOf(fixture(`${which}/input.xml`));
  const trace = loadTrace(traceCase);
  let point = 'load';
  let traced = true;
  const columns: TableColumn[] = entries.map((e) => ({
    header: e.header ?? `${e.model}-${e.variable}`.toUpperCase(),
    format: e.format ?? '%s',
    javaType: traceValue(trace, 'load', e.model, e.variable).type,
    read: () => traceValue(trace, point, e.model, e.variable).value,
  }));
  const clock = [wallClock(ref[1]!), wallClock(ref[ref.length - 3]!)];
  const ours: (string | null)[] = [];
  const writer = new TableWriter(
    {
      delimiter,
      alignHeader: false,
      factor,
      systemDescription: ref[2]!.slice('System: '.length),
      caseDescription: ref[3]!.slice('Case:   '.length),
      noteDescription: ref[4]!.slice('Note:   '.length),
      programName: ref[0]!.slice('OpenSimKit output file created by '.length),
      now: () => clock.shift()!,
      write: (chunk) => {
        const lines = chunk.split('\n').slice(0, -1);
        for (const l of lines) ours.push(traced ? l : null);
      },
    },
    columns,
  );
  writer.writeHeader();
  point = 'step0';
  writer.writeFirstRow();
  for (let k = 1; k <= steps; k++) {
    traced = trace.has(`step${k}`);
    if (traced) point = `step${k}`;
    writer.afterStep();
  }
  traced = true;
  point = `step${steps}`;
  writer.writeEnd();
  ours.push(''); // the text ends with a newline
  return { ref, ours };
}

describe('TableWriter against the reference tables', () => {
  it.each([
    ['engine-on', 'engine-on', 300, 313],
    ['engine-on-factor10', 'engine-on', 300, 43],
    ['engine-off-2012', 'engine-off-2012', 731, 86],
    ['engine-off-factor1', 'engine-off-2012', 731, 744],
  ] as const)('%s: every traced row, the preamble and the footer are byte-identical', (which, traceCase, steps, lineCount) => {
    const { ref, ours } = replay(which, traceCase, steps);
    expect(ref.length).toBe(lineCount + 1);
    expect(ours.length).toBe(ref.length);
    let compared = 0;
    for (let i = 0; i < ref.length; i++) {
      if (ours[i] === null) continue;
      expect(ours[i], `line ${i + 1}`).toBe(ref[i]);
      compared++;
    }
    // preamble 8 + footer 3 + trailing '' + the traced rows (at least step0, a few steps and the end row)
    expect(compared).toBeGreaterThanOrEqual(12 + 4);
    expect(ref[7]!.startsWith('Mission Time\t')).toBe(true);
  });
});

/** A writer over fixed columns whose values the test sets. */
function harness(opts: Partial<TableWriterOptions>, cols: { header: string; format?: string; javaType?: JavaType; value: JavaValue }[]) {
  const chunks: string[] = [];
  let t = 1_343_481_123_421;
  const columns: TableColumn[] = cols.map((c) => ({ header: c.header, format: c.format ?? '%s', javaType: c.javaType ?? 'double', read: () => c.value }));
  const writer = new TableWriter(
    {
      delimiter: '\\t',
      alignHeader: false,
      factor: 1,
      systemDescription: 'S',
      caseDescription: 'C',
      noteDescription: 'N',
      programName: 'osk-web test',
      now: () => (t += 212_360) - 212_360,
      write: (c) => chunks.push(c),
      ...opts,
    },
    columns,
  );
  return { writer, chunks, cols, text: () => chunks.join('') };
}

describe('TableWriter', () => {
  it('writes the 7 preamble lines, the header on line 8 and OSK footer', () => {
    const h = harness({ systemDescription: null }, [{ header: 'Mission Time', format: '%1$tFT%1$tH:%1$tM:%1$tS.%1$tL', javaType: 'long', value: 0 }, { header: 'X', value: 1.5 }]);
    h.writer.writeHeader();
    h.writer.writeFirstRow();
    h.writer.writeEnd();
    expect(h.text().split('\n')).toEqual([
      'OpenSimKit output file created by osk-web test',
      'Start time: 2012-07-28T13:12:03.421',
      'System: null',
      'Case:   C',
      'Note:   N',
      '',
      'Result-table:',
      'Mission Time\tX',
      '1970-01-01T00:00:00.000\t1.5',
      '1970-01-01T00:00:00.000\t1.5',
      '',
      'End time: 2012-07-28T13:15:35.781',
      'Simulation duration: 0d 0h 3m 212s 212360mu ',
      '',
    ]);
  });

  it('writes one chunk per row and CRLF when asked', () => {
    const h = harness({ newline: '\r\n' }, [{ header: 'A', value: 1 }]);
    h.writer.writeHeader();
    const before = h.chunks.length;
    h.writer.writeFirstRow();
    h.writer.afterStep();
    expect(h.chunks.length).toBe(before + 2);
    expect(h.chunks.slice(before)).toEqual(['1.0\r\n', '1.0\r\n']);
    expect(h.chunks[0]!.split('\r\n').length).toBe(9);
  });

  it.each([
    [1, 25, 25],
    [10, 25, 2],
    [10, 30, 3],
    [0, 5, 5], // OSK turns factor <= 0 into 1
  ])('factor %i over %i steps writes %i interval rows', (factor, steps, rows) => {
    const h = harness({ factor }, [{ header: 'A', value: 1 }]);
    h.writer.writeHeader();
    h.writer.writeFirstRow();
    const start = h.chunks.length;
    for (let k = 0; k < steps; k++) h.writer.afterStep();
    expect(h.chunks.length - start).toBe(rows);
  });

  it('aligns headers: pads the header when the value is longer, the values when the header is', () => {
    const h = harness({ alignHeader: true, delimiter: ';' }, [
      { header: 'T', format: '%6.6f', value: 123.5 }, // d = 1 - 10 < 0: spaces before the header
      { header: 'A_LONG_HEADER', value: 2.5 }, // d = 13 - 3 > 0: spaces before every value
      { header: 'SAME', format: '%4.1f', value: 1 }, // d = 0
    ]);
    h.writer.writeHeader();
    h.cols[1]!.value = 12.25; // the padding is fixed at the header
    h.writer.writeFirstRow();
    const lines = h.text().split('\n');
    expect(lines[7]).toBe('         T;A_LONG_HEADER;SAME');
    expect(lines[8]).toBe('123.500000;          12.25; 1.0');
    const plain = harness({ alignHeader: false, delimiter: ';' }, [{ header: 'T', value: 123.5 }]);
    plain.writer.writeHeader();
    expect(plain.text().split('\n')[7]).toBe('T');
  });

  it('resolves the delimiter: backslash-t means TAB, anything else is literal', () => {
    const cols = [
      { header: 'A', value: 1 },
      { header: 'B', value: 2 },
    ];
    for (const [delimiter, expected] of [
      ['\\t', 'A\tB'],
      ['\t', 'A\tB'],
      [', ', 'A, B'],
      ['\\n', 'A\\nB'],
      ['', 'AB'],
    ]) {
      const h = harness({ delimiter }, cols);
      h.writer.writeHeader();
      expect(h.text().split('\n')[7]).toBe(expected);
    }
  });

  it('rounds ties half-up, prints NaN, infinities, strings, booleans and longs like Java', () => {
    const h = harness({}, [
      { header: 'TIE', format: '%6.6f', value: 1.0000005 },
      { header: 'TIE2', format: '%6.6f', value: 27998817.1063125 },
      { header: 'NAN', format: '%6.6f', value: NaN },
      { header: 'INF', format: '%6.6f', value: -Infinity },
      { header: 'S', javaType: 'String', value: 'Helium' },
      { header: 'NULL', javaType: 'String', value: null },
      { header: 'B', javaType: 'boolean', value: true },
      { header: 'L', javaType: 'long', value: 1267484120000 },
      { header: 'D', value: 1.2674841e9 },
      { header: 'NEGZERO', format: '%6.6f', value: -0 },
    ]);
    h.writer.writeHeader();
    h.writer.writeFirstRow();
    expect(h.text().split('\n')[8]).toBe('1.000001\t27998817.106313\t   NaN\t-Infinity\tHelium\tnull\ttrue\t1267484120000\t1.2674841E9\t-0.000000');
  });

  it('throws Java\'s conversion error when a row cannot be formatted', () => {
    expect(() => harness({}, [{ header: 'A', format: '%d', value: 1 }]).writer.writeFirstRow()).toThrow('d != java.lang.Double');
  });
});
