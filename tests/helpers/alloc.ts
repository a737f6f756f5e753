/**
 * Bytes a warm simulation step allocates on the V8 heap, measured without timing: the heap is
 * collected, a window of steps runs, and the growth of the used heap is the allocation, as long
 * as no collection ran inside the window (a PerformanceObserver reports every GC; such windows
 * are left out). Used by scripts/bench.ts and tests/alloc-budget.test.ts.
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';

/** `gc()`, also without --expose-gc (the flag can be set at run time and read in a new context). */
export function exposeGc(): () => void {
  const g = (globalThis as { gc?: () => void }).gc;
  if (g) return g;
  setFlagsFromString('--expose-gc');
  return runInNewContext('gc') as () => void;
}

/** Start times of the GCs since the observer began (entries arrive asynchronously). */
function gcWatcher(): { readonly starts: number[]; stop(): Promise<void> } {
  const starts: number[] = [];
  const observer = new PerformanceObserver((list) => {
    for (const e of list.getEntries()) starts.push(e.startTime);
  });
  observer.observe({ entryTypes: ['gc'] });
  return {
    starts,
    async stop() {
      // GC entries are queued: let them arrive before deciding which windows were clean.
      await new Promise((r) => setTimeout(r, 20));
      observer.disconnect();
    },
  };
}

export interface AllocationResult {
  /** Median over the clean windows [bytes per step]. */
  readonly bytesPerStep: number;
  /** Clean windows measured (each `window` steps, no GC inside). */
  readonly windows: number;
  /** Bytes per step of each clean window, ascending. */
  readonly samples: readonly number[];
}

/** Median bytes per call of `step` over the clean ones of `windows` windows of `window` calls each. */
export async function allocationPerStep(step: () => void, windows = 9, window = 40): Promise<AllocationResult> {
  const gc = exposeGc();
  const watch = gcWatcher();
  const spans: { t0: number; t1: number; bytes: number }[] = [];
  for (let w = 0; w < windows; w++) {
    gc();
    const t0 = performance.now();
    const h0 = process.memoryUsage().heapUsed;
    for (let i = 0; i < window; i++) step();
    const h1 = process.memoryUsage().heapUsed;
    spans.push({ t0, t1: performance.now(), bytes: (h1 - h0) / window });
  }
  await watch.stop();
  // A window with a GC inside measured too little; the gc() before each window is not inside it.
  const clean = spans.filter((s) => !watch.starts.some((t) => t > s.t0 && t < s.t1)).map((s) => s.bytes);
  clean.sort((a, b) => a - b);
  return { bytesPerStep: clean.length ? clean[clean.length >> 1]! : NaN, windows: clean.length, samples: clean };
}
