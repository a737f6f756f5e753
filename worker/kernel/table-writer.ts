/**
 * OSK's result table (TabGenerator), byte-compatible with the reference tables apart from the
 * wall-clock lines and the program name: preamble, header on line 8, a first row before any
 * step, a row every `factor` steps, a last row and the footer on stop.
 */
import { compileJavaFormat, formatDateTimeMs, type JavaFormatter, type JavaType, type JavaValue } from './java-format.js';

export interface TableColumn {
  /** Final header text (the `header` attribute or UPPERCASE(model + "-" + variable)). */
  readonly header: string;
  /** Java format, '%s' by default. */
  readonly format: string;
  readonly javaType: JavaType;
  read(): JavaValue;
}

export interface TableWriterOptions {
  /** As written in the XML; the two characters `\t` mean TAB. */
  delimiter: string;
  alignHeader: boolean;
  /** A row every `factor` steps (OSK turns factor ≤ 0 into 1). */
  factor: number;
  systemDescription: string | null;
  caseDescription: string | null;
  noteDescription: string | null;
  /** Line 1: `OpenSimKit output file created by ${programName}`. */
  programName: string;
  newline?: '\n' | '\r\n';
  /** Wall clock in ms. */
  now(): number;
  write(chunk: string): void;
  /** Whether the current state falls in logOutput's start/end window (OSK 3.7 ignores them: every row). */
  inWindow?(): boolean;
}

/** Where a table stands between two steps (kept in a snapshot, so a restored run writes the same rows). */
export interface TablePosition {
  /** Steps since the last row. */
  readonly stepcount: number;
  /** The header texts and value padding that alignHeader measured when the table began. */
  readonly headers: readonly string[];
  readonly padding: readonly string[];
  readonly rows: number;
}

const MS_PER = [86400000, 3600000, 60000, 1000, 1];
const UNITS = ['d', 'h', 'm', 's', 'mu'];

export class TableWriter {
  private readonly formatters: readonly JavaFormatter[];
  private readonly delimiter: string;
  private readonly newline: string;
  private readonly factor: number;
  /** Spaces before each value when alignHeader found the header longer than the value. */
  private padding: string[];
  /** The texts of the row being written, reused from row to row. */
  private readonly cells: string[];
  private headers: string[];
  private stepcount = 1;
  private rows = 0;
  private startTime = 0;

  /** As in OSK, the mission time is an ordinary column (the XML's timeHandler entry). */
  constructor(
    private readonly opts: TableWriterOptions,
    private readonly columns: readonly TableColumn[],
  ) {
    this.formatters = columns.map((c) => compileJavaFormat(c.format, c.javaType));
    // TabGenerator compares with the escaped text: only a backslash and a 't' mean TAB.
    this.delimiter = opts.delimiter === '\\t' ? '\t' : opts.delimiter;
    this.newline = opts.newline ?? '\n';
    this.factor = opts.factor > 0 ? Math.trunc(opts.factor) : 1;
    this.padding = columns.map(() => '');
    this.cells = columns.map(() => '');
    this.headers = columns.map((c) => c.header);
  }

  position(): TablePosition {
    return { stepcount: this.stepcount, headers: [...this.headers], padding: [...this.padding], rows: this.rows };
  }

  /** Continues at a snapshot's position; the header (if still to be written) is the saved one. */
  resume(p: TablePosition, writeHeader: boolean): void {
    this.stepcount = p.stepcount;
    this.headers = [...p.headers];
    this.padding = [...p.padding];
    this.rows = p.rows;
    if (writeHeader) this.writeHeader(true);
  }

  /** tabInit: the preamble and the header line (line 8); alignment is measured on the current values. */
  writeHeader(resumed = false): void {
    const nl = this.newline;
    const o = this.opts;
    this.startTime = o.now();
    if (!resumed && o.alignHeader) {
      this.headers = this.columns.map((c, i) => {
        const d = c.header.length - this.formatters[i]!(c.read()).length;
        this.padding[i] = d > 0 ? ' '.repeat(d) : '';
        return d < 0 ? ' '.repeat(-d) + c.header : c.header;
      });
    }
    const headers = this.headers;
    // Java concatenates a null description as "null".
    o.write(
      `OpenSimKit output file created by ${o.programName}${nl}` +
        `Start time: ${formatDateTimeMs(this.startTime)}${nl}` +
        `System: ${o.systemDescription}${nl}` +
        `Case:   ${o.caseDescription}${nl}` +
        `Note:   ${o.noteDescription}${nl}` +
        nl +
        `Result-table:${nl}` +
        headers.join(this.delimiter) +
        nl,
    );
  }

  /** The row after the initial iteration, before any time step. */
  writeFirstRow(): void {
    this.writeRow();
  }

  /** tabIntervalWrite: rows after steps factor, 2·factor, … */
  afterStep(): void {
    if (this.stepcount === this.factor) {
      this.writeRow();
      this.stepcount = 0;
    }
    this.stepcount++;
  }

  /** tabEndWrite: a row with the current values (unless there is no state worth a row), then the footer. */
  writeEnd(withRow = true): void {
    if (withRow) this.writeRow();
    const nl = this.newline;
    const end = this.opts.now();
    const elapsed = end - this.startTime;
    // Each unit is the whole duration in that unit, not a remainder; OSK calls ms "mu".
    const duration = MS_PER.map((ms, i) => Math.trunc(elapsed / ms) + UNITS[i]!).join(' ');
    this.opts.write(`${nl}End time: ${formatDateTimeMs(end)}${nl}Simulation duration: ${duration} ${nl}`);
  }

  private writeRow(): void {
    if (this.opts.inWindow && !this.opts.inWindow()) return;
    const cols = this.columns;
    // One join into a flat string: appending would make a cons string per delimiter and value.
    const cells = this.cells;
    for (let i = 0; i < cols.length; i++) {
      cells[i] = this.padding[i]! + this.formatters[i]!(cols[i]!.read());
    }
    this.rows++;
    this.opts.write(cells.join(this.delimiter) + this.newline);
  }
}
