/**
 * Compares a running simulation with a Java full-state trace: every declared variable of every
 * registered instance (models and ports) that the trace also has.
 */
import type { Simulation } from '../../worker/kernel/simulation.js';
import type { Trace } from './trace.js';

export interface Mismatch {
  readonly instance: string;
  readonly field: string;
  readonly ours: string;
  readonly java: string;
  readonly rel: number;
}

function relDiff(a: number, b: number): number {
  if (a === b || (Number.isNaN(a) && Number.isNaN(b))) return 0;
  const scale = Math.max(Math.abs(a), Math.abs(b));
  return scale < 1e-12 ? Math.abs(a - b) : Math.abs(a - b) / scale;
}

export function compareWithTrace(sim: Simulation, trace: Trace, point: string, rtol: number): Mismatch[] {
  const byInstance = trace.get(point);
  if (!byInstance) throw new Error(`trace has no point ${point}`);
  const out: Mismatch[] = [];
  for (const name of sim.instances.names()) {
    const inst = sim.instances.get(name)!;
    const fields = byInstance.get(name);
    if (!fields) continue;
    for (const [field, spec] of Object.entries(inst.variables)) {
      const row = fields.get(field);
      if (!row) continue;
      const ours = (inst.target as Record<string, unknown>)[field];
      if (spec.type === 'double' || spec.type === 'int' || spec.type === 'long') {
        const rel = relDiff(ours as number, Number(row.value));
        if (rel > rtol) out.push({ instance: name, field, ours: String(ours), java: row.value, rel });
      } else if (spec.type === 'double[]') {
        const java = row.value.trim().split(' ').map(Number);
        const arr = ours as number[];
        const rel = Math.max(...java.map((v, i) => relDiff(arr[i]!, v)));
        if (rel > rtol) out.push({ instance: name, field, ours: arr.join(' '), java: row.value, rel });
      }
    }
  }
  return out;
}
