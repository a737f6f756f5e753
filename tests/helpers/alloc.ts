/**
 * Bytes a warm simulation step allocates on the V8 heap, measured without timing: the growth of
 * the used heap over a window of steps is the allocation, as long as no collection ran inside
 * the window (a PerformanceObserver reports every GC; such windows are left out). No collection
 * is forced between windows: forced full GCs age the code of rarely run functions (the hourly
 * Earth orientation, say) back into the interpreter, which boxes every double, and made the
 * figure jump between runs. Used by scripts/bench.ts and tests/alloc-budget.test.ts.
 */
import { PerformanceObserver } from 'node:perf_hooks';

/** The [start, end] of every GC since the observer began (entries arrive asynchronously). */
function gcWatcher(): { readonly spans: [number, number][]; stop(): Promise<void> } {
  const spans: [number, number][] = [];
  const observer = new PerformanceObserver((list) => {
    for (const e of list.getEntries()) spans.push([e.startTime, e.startTime + e.duration]);
  });
  observer.observe({ entryTypes: ['gc'] });
  return {
    spans,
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
  const watch = gcWatcher();
  const spans: { t0: number; t1: number; bytes: number }[] = [];
  for (let w = 0; w < windows; w++) {
    const t0 = performance.now();
    const h0 = process.memoryUsage().heapUsed;
    for (let i = 0; i < window; i++) step();
    const h1 = process.memoryUsage().heapUsed;
    spans.push({ t0, t1: performance.now(), bytes: (h1 - h0) / window });
  }
  await watch.stop();
  // A window with a GC inside measured too little.
  const clean = spans.filter((s) => !watch.spans.some(([a, b]) => b > s.t0 && a < s.t1)).map((s) => s.bytes);
  clean.sort((a, b) => a - b);
  return { bytesPerStep: clean.length ? clean[clean.length >> 1]! : NaN, windows: clean.length, samples: clean };
}
