/**
 * The columns of the telemetry frames: the logged columns of the result table, then the
 * variables clients subscribed to, in subscription order. Shared by Simulation and the tests'
 * fake so that both validate and read subscriptions the same way.
 */
import type { VarType } from './model.js';
import type { InstanceRegistry, TableColumnInfo } from './simulation-types.js';
import { own } from './values.js';
import { compileFrameReader } from './field-reads.js';

/** The variable types a frame can carry (as doubles; booleans as 0/1). */
export const NUMERIC_TYPES: ReadonlySet<VarType> = new Set(['double', 'int', 'long', 'boolean']);

/** A column's value source: `target[variable]`. */
export interface ColumnSource {
  readonly column: TableColumnInfo;
  readonly target: Record<string, unknown>;
}

export class TelemetryLayout {
  private readonly sources: ColumnSource[];
  private _columns: readonly TableColumnInfo[];
  private reader: (out: Float64Array) => void;
  private readonly listeners: ((columns: readonly TableColumnInfo[]) => void)[] = [];

  constructor(
    private readonly instances: InstanceRegistry,
    logged: readonly ColumnSource[],
  ) {
    this.sources = [...logged];
    this._columns = logged.map((s) => s.column);
    this.reader = this.compileReader();
  }

  private compileReader(): (out: Float64Array) => void {
    return compileFrameReader(this.sources.map((s) => ({ target: s.target, variable: s.column.variable })));
  }

  get columns(): readonly TableColumnInfo[] {
    return this._columns;
  }

  /** Adds a numeric scalar variable of any instance; an existing column is returned as it is. */
  subscribe(instance: string, variable: string): TableColumnInfo {
    const existing = this._columns.find((c) => c.model === instance && c.variable === variable);
    if (existing) return existing;
    const inst = this.instances.get(instance);
    if (!inst) throw new Error(`The instance "${instance}" is unknown!`);
    const spec = own(inst.variables, variable);
    if (!spec) throw new Error(`The field "${variable}" does not exist in class "${inst.className}"!`);
    if (spec.type.endsWith('[]')) throw new Error(`The field "${variable}" of class "${inst.className}" is an array; only scalar fields can be subscribed to!`);
    if (!NUMERIC_TYPES.has(spec.type)) throw new Error(`The field "${variable}" of class "${inst.className}" is not numeric (${spec.type}) and cannot be subscribed to!`);
    const header = `${instance}-${variable}`.toUpperCase();
    const column: TableColumnInfo = spec.unit === undefined ? { header, model: instance, variable } : { header, model: instance, variable, unit: spec.unit };
    this.sources.push({ column, target: inst.target as Record<string, unknown> });
    // A new array: holders of the old one keep a consistent (older) layout.
    this._columns = [...this._columns, column];
    this.reader = this.compileReader();
    for (const l of this.listeners) l(this._columns);
    return column;
  }

  onLayout(listener: (columns: readonly TableColumnInfo[]) => void): () => void {
    return addListener(this.listeners, listener);
  }

  /** Writes the current value of every column; `values` has one slot per column. */
  read(values: Float64Array): void {
    this.reader(values);
  }
}

/** Adds a listener to a list; returns the function that removes it. */
export function addListener<T>(list: T[], item: T): () => void {
  list.push(item);
  return () => {
    const i = list.indexOf(item);
    if (i >= 0) list.splice(i, 1);
  };
}
