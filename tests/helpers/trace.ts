/**
 * Reads the Java OSK 3.7 full-state traces (tests/fixtures/traces/*.tsv): every field of every
 * instance at chosen points (load, step0, step1, ...). Values are Java toString texts.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export type TraceCase = 'engine-on' | 'engine-off-2012';

export interface TraceRow {
  readonly kind: string;
  readonly type: string;
  readonly value: string;
}

/** point → instance → field → row */
export type Trace = Map<string, Map<string, Map<string, TraceRow>>>;

const cache = new Map<TraceCase, Trace>();

export function loadTrace(which: TraceCase): Trace {
  const hit = cache.get(which);
  if (hit) return hit;
  const path = fileURLToPath(new URL(`../fixtures/traces/${which}.tsv`, import.meta.url));
  const trace: Trace = new Map();
  const lines = readFileSync(path, 'utf8').split('\n');
  for (let i = 1; i < lines.length; i++) {
    const line = lines[i]!;
    if (!line) continue;
    const [point, instance, field, kind, type, ...rest] = line.split('\t');
    let byInst = trace.get(point!);
    if (!byInst) trace.set(point!, (byInst = new Map()));
    let byField = byInst.get(instance!);
    if (!byField) byInst.set(instance!, (byField = new Map()));
    byField.set(field!, { kind: kind!, type: type!, value: rest.join('\t') });
  }
  cache.set(which, trace);
  return trace;
}

function row(t: Trace, point: string, instance: string, field: string): TraceRow {
  const r = t.get(point)?.get(instance)?.get(field);
  if (!r) throw new Error(`trace has no ${point} ${instance}.${field}`);
  return r;
}

/** A double (or int/long) field as a number. */
export function traceNumber(t: Trace, point: string, instance: string, field: string): number {
  return Number(row(t, point, instance, field).value);
}

/** A double[] field as numbers. */
export function traceArray(t: Trace, point: string, instance: string, field: string): number[] {
  const v = row(t, point, instance, field).value.trim();
  return v === '' ? [] : v.split(' ').map(Number);
}

export function traceString(t: Trace, point: string, instance: string, field: string): string {
  return row(t, point, instance, field).value;
}

/** All fields of one instance at one point. */
export function traceFields(t: Trace, point: string, instance: string): Map<string, TraceRow> {
  const f = t.get(point)?.get(instance);
  if (!f) throw new Error(`trace has no ${point} ${instance}`);
  return f;
}
