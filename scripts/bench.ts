/**
 * Benchmarks (not tests): steps/s of the full 24-model stage with every step logged to a
 * table, and the memory of a long run. Prints `<case>: <N> steps/s, <us> us/step, peak heap <MB> MB`.
 */
import { readFileSync } from 'node:fs';
import { getHeapStatistics } from 'node:v8';
import { loadSimulation } from '../worker/kernel/simulation.js';
import { SimLog } from '../worker/kernel/log.js';

const MJD_PIN = '23_Environment.timeOriginMJD=56114.54898148148';

function bench(name: string, file: string, steps: number): void {
  const xml = readFileSync(file, 'utf8');
  const sim = loadSimulation(xml, file, { sets: [MJD_PIN], log: new SimLog('error') });
  let bytes = 0;
  sim.onTable((chunk) => {
    bytes += chunk.length;
  });
  let peak = 0;
  const t0 = performance.now();
  sim.start();
  for (let i = 0; i < steps; i++) {
    sim.step();
    if ((i & 1023) === 0) peak = Math.max(peak, getHeapStatistics().used_heap_size);
  }
  sim.finish();
  const ms = performance.now() - t0;
  peak = Math.max(peak, getHeapStatistics().used_heap_size);
  const rate = Math.round((steps / ms) * 1000);
  console.log(`${name}: ${rate} steps/s, ${((ms * 1000) / steps).toFixed(1)} us/step, peak heap ${(peak / 2 ** 20).toFixed(1)} MB (${steps} steps, ${(bytes / 1024).toFixed(0)} KiB table)`);
}

const fixtures = new URL('../tests/fixtures/', import.meta.url).pathname;
const factor1 = (which: string) => `${fixtures}${which}/input.xml`;
bench('engine-off', factor1('engine-off-factor1'), 20000);
bench('engine-on', factor1('engine-on'), 300);
bench('engine-on (warm, 3000 steps)', factor1('engine-on'), 3000);
