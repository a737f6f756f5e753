/**
 * Benchmarks (not tests). First the issue-13 cases (engine-off-2012: 731 steps, every 10th row
 * logged; engine-on-factor10: 300 steps) per physics profile: warm µs/step (median of 5 runs and
 * the best), bytes allocated per warm step, and a fresh osk-sim process (wall and CPU). Then
 * steps/s of the full stage with every step logged, under both profiles, and the memory of a long
 * run. docs/performance.md keeps the figures with the machine they were measured on.
 */
import { CORRECTED_PROFILE, OSK37_PROFILE, withQuirks, type SimulationProfile } from '../worker/kernel/profile.js';
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { getHeapStatistics } from 'node:v8';
import { loadSimulation } from '../worker/kernel/simulation.js';
import { SimLog } from '../worker/kernel/log.js';
import { TEST_PROFILE } from '../tests/helpers/test-models.js';
import { allocationPerStep } from '../tests/helpers/alloc.js';
import { loadavg } from 'node:os';

const MJD_PIN = '23_Environment.timeOriginMJD=56114.54898148148';

interface RunResult {
  /** Stepping: start(), the steps and finish(), rows written. */
  readonly ms: number;
  /** Reading the XML and building the system (the gravity field included). */
  readonly loadMs: number;
  readonly peak: number;
  readonly bytes: number;
}

/** One run of a reference input from load to finish, every step written to a table. */
function runCase(file: string, steps: number, profile: SimulationProfile): RunResult {
  const xml = readFileSync(file, 'utf8');
  const t0 = performance.now();
  const sim = loadSimulation(xml, file, { sets: [MJD_PIN], log: new SimLog('error'), profile });
  const t1 = performance.now();
  let bytes = 0;
  sim.onTable((chunk) => {
    bytes += chunk.length;
  });
  let peak = 0;
  sim.start();
  for (let i = 0; i < steps; i++) {
    sim.step();
    if ((i & 1023) === 0) peak = Math.max(peak, getHeapStatistics().used_heap_size);
  }
  sim.finish();
  return { ms: performance.now() - t1, loadMs: t1 - t0, peak: Math.max(peak, getHeapStatistics().used_heap_size), bytes };
}

/** The best of a few runs after a first (cold JIT) one, which is reported too. */
function bench(name: string, file: string, steps: number, runs = 5, profile: SimulationProfile = OSK37_PROFILE): number {
  const cold = runCase(file, steps, profile);
  let best = cold;
  for (let i = 0; i < runs; i++) {
    const r = runCase(file, steps, profile);
    if (r.ms < best.ms) best = r;
  }
  const rate = (r: RunResult) => Math.round((steps / r.ms) * 1000);
  console.log(`${name} [${profile.name}]: ${rate(best)} steps/s, ${((best.ms * 1000) / steps).toFixed(1)} us/step, peak heap ${(best.peak / 2 ** 20).toFixed(1)} MB (${steps} steps, ${(best.bytes / 1024).toFixed(0)} KiB table; load ${best.loadMs.toFixed(1)} ms; first run in a fresh process ${rate(cold)} steps/s, load ${cold.loadMs.toFixed(0)} ms)`);
  return best.ms / steps;
}

/**
 * Both profiles on one case. corrected writes only logOutput's start–end window, so for the cost
 * per step it runs with every row written, as osk-3.7 does.
 */
function benchBoth(name: string, file: string, steps: number, runs = 5): void {
  const osk = bench(name, file, steps, runs, OSK37_PROFILE);
  const corrected = bench(name, file, steps, runs, withQuirks(CORRECTED_PROFILE, { logOutputWindowIgnored: true }));
  console.log(`${name}: corrected costs ${(corrected / osk).toFixed(2)}× osk-3.7 per step (every row written in both)`);
}

/** A long run of a small test system: the heap must not grow with the number of steps. */
function longRun(steps: number): void {
  const xml = `<?xml version="1.0"?><OpenSimKitConfigFile>
    <system><timeHandler><variable name="simulatedMissionTimeString">2010-03-01T22:55:00.000+0000</variable>
    <variable name="stepSize">1000</variable></timeHandler></system>
    <models><model name="P" class="test.Provider"/><model name="S" class="test.Subscriber"/></models>
    <providerSubscriberTable><entry name="e"><provider model="P" variable="vec"/><subscriber model="S" variable="inVec"/></entry></providerSubscriberTable>
    <meshes><mesh name="m" level="top"><model>P</model><model>S</model></mesh></meshes>
    <logOutput start="0" end="1" factor="1" delimiter="\\t">
      <entry model="timeHandler" variable="simulatedMissionTime" header="Mission Time" format="%1$tFT%1$tH:%1$tM:%1$tS.%1$tL"/>
      <entry model="P" variable="count" format="%6.6f"/><entry model="S" variable="seenVec0"/></logOutput>
  </OpenSimKitConfigFile>`;
  const sim = loadSimulation(xml, 'long-run.xml', { log: new SimLog('error'), profile: TEST_PROFILE });
  let rows = 0;
  sim.onTable(() => rows++);
  sim.onFrame(() => undefined);
  sim.start();
  const heapAt: number[] = [];
  const t0 = performance.now();
  for (let i = 1; i <= steps; i++) {
    sim.step();
    if (i === steps / 10 || i === steps) {
      globalThis.gc?.();
      heapAt.push(getHeapStatistics().used_heap_size / 2 ** 20);
    }
  }
  sim.finish();
  const ms = performance.now() - t0;
  console.log(`long run: ${Math.round((steps / ms) * 1000)} steps/s, ${((ms * 1000) / steps).toFixed(2)} us/step, heap ${heapAt[0]!.toFixed(1)} MB after ${steps / 10} steps, ${heapAt[1]!.toFixed(1)} MB after ${steps} steps (${rows} table chunks)`);
}

const fixtures = new URL('../tests/fixtures/', import.meta.url).pathname;
const factor1 = (which: string) => `${fixtures}${which}/input.xml`;
const cli = new URL('../bin/osk-sim.mjs', import.meta.url).pathname;

/** corrected writes only logOutput's start–end window; in process it writes the rows osk-3.7 writes. */
const inProcessProfile = (p: SimulationProfile) => (p.name === 'corrected' ? withQuirks(p, { logOutputWindowIgnored: true }) : p);

/** Timed steps of one run (start to finish, rows written), in µs per step. */
function warmRun(xml: string, file: string, steps: number, profile: SimulationProfile): number {
  const sim = loadSimulation(xml, file, { sets: [MJD_PIN], log: new SimLog('error'), profile });
  sim.onTable(() => undefined);
  // The load's garbage and the new system itself fill the young generation: collected now, the
  // copying of the system out of it (1–3 ms, a cost of the load) is not timed as steps.
  globalThis.gc?.({ type: 'minor' });
  const t0 = performance.now();
  sim.start();
  for (let i = 0; i < steps; i++) sim.step();
  sim.finish();
  return ((performance.now() - t0) * 1000) / steps;
}

/** Bytes per warm step: windows of 40 steps inside one run, after 20 steps to settle. */
async function allocation(xml: string, file: string, steps: number, profile: SimulationProfile): Promise<number> {
  const sim = loadSimulation(xml, file, { sets: [MJD_PIN], log: new SimLog('error'), profile });
  sim.onTable(() => undefined);
  sim.start();
  for (let i = 0; i < 20; i++) sim.step();
  const window = 40;
  const r = await allocationPerStep(() => sim.step(), Math.floor((steps - 20) / window), window);
  sim.finish();
  return r.bytesPerStep;
}

/** A fresh osk-sim process: wall time here, CPU time (all threads) reported by the child at exit. */
function coldProcess(args: readonly string[]): { wallMs: number; cpuMs: number } {
  const report = `import{writeSync}from'node:fs';process.on('exit',()=>{const u=process.cpuUsage();writeSync(3,String(u.user+u.system))})`;
  const t0 = performance.now();
  const r = spawnSync(process.execPath, ['--import', `data:text/javascript,${encodeURIComponent(report)}`, cli, ...args, '--quiet'], { stdio: ['ignore', 'ignore', 'pipe', 'pipe'] });
  const wallMs = performance.now() - t0;
  if (r.status !== 0) throw new Error(`osk-sim ${args.join(' ')}: exit ${r.status}: ${r.stderr}`);
  return { wallMs, cpuMs: Number(r.output[3]!.toString()) / 1000 };
}

const WARMUP_STEPS = 3000;
const median = (xs: readonly number[]) => [...xs].sort((a, b) => a - b)[xs.length >> 1]!;

/** One issue-13 case under one profile. */
async function kernelCase(name: string, steps: number, profile: SimulationProfile): Promise<void> {
  const file = factor1(name);
  const xml = readFileSync(file, 'utf8');
  const p = inProcessProfile(profile);
  // V8 settles after a few thousand steps of JIT work; the first of them are not "warm".
  for (let done = 0; done < WARMUP_STEPS; done += steps) warmRun(xml, file, steps, p);
  const runs = Array.from({ length: 5 }, () => warmRun(xml, file, steps, p));
  const bytes = await allocation(xml, file, steps, p);
  const cold = Array.from({ length: 3 }, () => coldProcess([file, '/dev/null', '--steps', String(steps), '--physics', profile.name, '--set', MJD_PIN]));
  const best = cold.reduce((a, b) => (b.wallMs < a.wallMs ? b : a));
  console.log(
    `${name} [${profile.name}]: warm ${median(runs).toFixed(1)} us/step (median of 5; best ${Math.min(...runs).toFixed(1)}), ` +
      `${bytes.toFixed(0)} B allocated/step; fresh osk-sim process ${(best.wallMs / 1000).toFixed(3)} s wall, ${(best.cpuMs / 1000).toFixed(3)} s CPU (best of 3)`,
  );
}

console.log(`load average ${loadavg().map((l) => l.toFixed(2)).join(' ')} (${process.version})`);
for (const [name, steps] of [['engine-off-2012', 731], ['engine-on-factor10', 300]] as const) {
  for (const profile of [OSK37_PROFILE, CORRECTED_PROFILE]) await kernelCase(name, steps, profile);
}

benchBoth('engine-off', factor1('engine-off-factor1'), 731);
benchBoth('engine-on', factor1('engine-on'), 300);
benchBoth('engine-off (20000 steps)', factor1('engine-off-factor1'), 20000, 1);
benchBoth('engine-on (3000 steps)', factor1('engine-on'), 3000, 1);
longRun(1_000_000);

/** Whole osk-sim processes: the 731-step reference case, and the time to an input error. */
function processTimes(): void {
  const time = (args: string[]) => {
    const t0 = performance.now();
    spawnSync(process.execPath, [cli, ...args, '--quiet']);
    return performance.now() - t0;
  };
  const best = (args: string[]) => Math.min(time(args), time(args), time(args));
  console.log(`osk-sim process, engine-off-2012 731 steps: ${best([factor1('engine-off-2012'), '/dev/null', '--steps', '731', '--physics', 'osk-3.7', '--set', MJD_PIN]).toFixed(0)} ms`);
  console.log(`osk-sim process, input error (missing file): ${best(['/nonexistent.xml', '/dev/null']).toFixed(0)} ms`);
}
processTimes();
