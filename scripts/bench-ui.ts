/**
 * UI benchmark (not a test), in headless Chromium with software WebGL, on the issue-9 layout:
 * Cmd and Log windows, ground track, 3D view and four live plots, the simulation at full speed
 * in the Web Worker. Prints: time until the page is usable (default input loaded, Run enabled),
 * frames/s, p95 and worst frame, frames over 50 ms, command reply latency (median, p95, max),
 * the worker's steps/s with every panel open against none — and all of it again while another
 * process keeps one core busy. The machine's load average is printed alongside: figures from a
 * shared machine are low.
 *
 * `--long MINUTES` (npm run bench:long) instead runs at full speed for that long and prints the
 * page's JS heap and the browser's total memory each minute; they must stay flat within 10 %.
 *
 * `--trace` records a Chromium trace of the full layout's window and prints, for every task over
 * 50 ms on the page's main thread, where its time went (script, GC, layout and paint, commit to
 * the compositor, and the rest: time the thread was not running our work), and the functions
 * most often on the CPU during those tasks.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import type { Page } from 'playwright-core';
import { command, commandLatency, createPlot, startApp } from '../tests/helpers/app-harness.js';

const PLOTS = [['20_ENGINE-THRUST', '22_STRUCTURE-SCPOSALT'], ['17_TANK-PFUT', '17_TANK-POXT'], ['22_STRUCTURE-SCVELOCITYX', '22_STRUCTURE-SCVELOCITYY', '22_STRUCTURE-SCVELOCITYZ'], ['22_STRUCTURE-SCPOSLAT', '22_STRUCTURE-SCPOSLON']];
const WINDOW_MS = 10_000;

const args = process.argv.slice(2);
const longAt = args.indexOf('--long');
const longMinutes = longAt >= 0 ? Number(args[longAt + 1] ?? 30) : 0;
const tracing = args.includes('--trace');

const load = () => loadavg().map((l) => l.toFixed(2)).join(' ');
const quantile = (xs: number[], q: number) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(q * xs.length))] ?? NaN;

/** Frame intervals over `ms`, measured in the page. */
function frames(page: Page, ms: number): Promise<number[]> {
  return page.evaluate(
    (span) =>
      new Promise<number[]>((resolve) => {
        const dts: number[] = [];
        let last = performance.now();
        const t0 = last;
        const tick = (now: number) => {
          dts.push(now - last);
          last = now;
          if (now - t0 < span) requestAnimationFrame(tick);
          else resolve(dts);
        };
        requestAnimationFrame(tick);
      }),
    ms,
  );
}

const stepCount = async (page: Page) => Number(await page.getByTestId('run-state-step').textContent());

/** Steps per second the worker does over `ms`. */
async function stepRate(page: Page, ms: number): Promise<number> {
  const s0 = await stepCount(page);
  const t0 = Date.now();
  await page.waitForTimeout(ms);
  return ((await stepCount(page)) - s0) / ((Date.now() - t0) / 1000);
}

async function measure(page: Page, label: string): Promise<void> {
  const dts = await frames(page, WINDOW_MS);
  const total = dts.reduce((a, b) => a + b, 0);
  const latencies: number[] = [];
  for (let i = 0; i < 20; i++) latencies.push(await commandLatency(page, 'get 22_Structure scPosAlt'));
  const rate = await stepRate(page, 3000);
  console.log(
    `ui ${label}: ${((dts.length / total) * 1000).toFixed(1)} frames/s, p95 frame ${quantile(dts, 0.95).toFixed(1)} ms, max ${Math.max(...dts).toFixed(0)} ms, ` +
      `${dts.filter((d) => d > 50).length} frames > 50 ms; reply median ${quantile(latencies, 0.5).toFixed(1)} ms, p95 ${quantile(latencies, 0.95).toFixed(1)} ms, ` +
      `max ${Math.max(...latencies).toFixed(1)} ms; worker ${rate.toFixed(0)} steps/s (load average ${load()})`,
  );
}

interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  ts: number;
  dur?: number;
  id?: string;
  args?: { name?: string; data?: { startTime?: number; timeDeltas?: number[]; cpuProfile?: { nodes?: ProfileNode[]; samples?: number[] } } };
}
interface ProfileNode {
  id: number;
  parent?: number;
  callFrame: { functionName: string; url?: string; lineNumber?: number };
}

/** Records the page's main thread for `ms` and prints what its tasks over 50 ms spent their time on. */
async function traceLongTasks(page: Page, ms: number): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const events: TraceEvent[] = [];
  cdp.on('Tracing.dataCollected', (e) => events.push(...(e.value as unknown as TraceEvent[])));
  await cdp.send('Tracing.start', { categories: 'devtools.timeline,disabled-by-default-devtools.timeline,v8.gc,disabled-by-default-v8.cpu_profiler', transferMode: 'ReportEvents' });
  await page.waitForTimeout(ms);
  const complete = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
  await cdp.send('Tracing.end');
  await complete;
  const main = new Set(events.filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
  const onMain = events.filter((e) => e.ph === 'X' && main.has(`${e.pid}:${e.tid}`));
  const long = onMain.filter((e) => e.name === 'RunTask' && e.dur! > 50_000);
  // Outermost events of a kind only: nested ones are counted in their parent.
  const kinds: [string, RegExp][] = [['script', /^(FunctionCall|EvaluateScript|TimerFire)$/], ['gc', /^(MajorGC|MinorGC)$/], ['layout+paint', /^(Layout|UpdateLayoutTree|PrePaint|Paint|Layerize)$/], ['commit', /^Commit$/]];
  for (const task of long.sort((a, b) => b.dur! - a.dur!).slice(0, 10)) {
    const end = task.ts + task.dur!;
    const inside = onMain.filter((e) => e !== task && e.ts >= task.ts && e.ts + e.dur! <= end);
    const parts = kinds.map(([kind, re]) => {
      const own = inside.filter((e) => re.test(e.name));
      const outer = own.filter((e) => !own.some((o) => o !== e && o.ts <= e.ts && o.ts + o.dur! >= e.ts + e.dur!));
      return [kind, outer.reduce((sum, e) => sum + e.dur!, 0) / 1000] as const;
    });
    const rest = task.dur! / 1000 - parts.reduce((sum, [, v]) => sum + v, 0);
    console.log(`ui long task ${(task.dur! / 1000).toFixed(0)} ms: ${parts.map(([k, v]) => `${k} ${v.toFixed(0)}`).join(', ')}, other ${rest.toFixed(0)} ms`);
  }
  // CPU samples inside the long tasks, by the function on top of the stack.
  const profile = events.find((e) => e.name === 'Profile' && main.has(`${e.pid}:${e.tid}`));
  const nodes = new Map<number, ProfileNode>();
  const self = new Map<string, number>();
  let t = profile?.args?.data?.startTime ?? 0;
  let inLong = 0;
  for (const chunk of events.filter((e) => e.name === 'ProfileChunk' && e.id === profile?.id)) {
    const data = chunk.args!.data!;
    for (const n of data.cpuProfile?.nodes ?? []) nodes.set(n.id, n);
    (data.cpuProfile?.samples ?? []).forEach((id, i) => {
      t += data.timeDeltas?.[i] ?? 0;
      if (!long.some((k) => t >= k.ts && t <= k.ts + k.dur!)) return;
      inLong++;
      const f = nodes.get(id)?.callFrame;
      const name = f ? `${f.functionName || '(anonymous)'}${f.url ? ` ${f.url.split('/').pop()}:${f.lineNumber}` : ''}` : '?';
      self.set(name, (self.get(name) ?? 0) + 1);
    });
  }
  const top = [...self].sort((a, b) => b[1] - a[1]).slice(0, 12);
  console.log(`ui ${long.length} tasks > 50 ms in ${ms / 1000} s; CPU samples in them: ${top.map(([k, v]) => `${k} ${((v / Math.max(1, inLong)) * 100).toFixed(0)} %`).join(', ')} (load average ${load()})`);
}

async function closePanels(page: Page): Promise<void> {
  for (const id of await page.locator('.panel-head [data-testid$="-close"]').evaluateAll((els) => els.map((e) => e.getAttribute('data-testid')!))) {
    if (!/^(cmd-window|log-window)-/.test(id)) await page.getByTestId(id).click();
  }
}

async function openPanels(page: Page): Promise<void> {
  for (const [item] of [['menu-figures-ground-track'], ['menu-figures-3d']]) {
    await page.getByTestId('menu-figures').click();
    await page.getByTestId(item!).click();
  }
  for (const p of PLOTS) await createPlot(page, p);
}

/** A process that keeps one core busy (as a build or a second simulation would). */
function busyCore(): ChildProcess {
  return spawn(process.execPath, ['-e', 'for (;;) {}'], { stdio: 'ignore' });
}

/** Resident memory of this process's descendants (the browser and its children), in MB. */
function browserMemoryMb(): number {
  const children = (pid: number): number[] => {
    try {
      const kids = readFileSync(`/proc/${pid}/task/${pid}/children`, 'utf8').trim().split(/\s+/).filter(Boolean).map(Number);
      return [pid, ...kids.flatMap(children)];
    } catch {
      return [pid];
    }
  };
  let kb = 0;
  for (const pid of children(process.pid).slice(1)) {
    try {
      kb += Number(/VmRSS:\s+(\d+)/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'))?.[1] ?? 0);
    } catch {
      // The process ended meanwhile.
    }
  }
  return kb / 1024;
}

const app = await startApp();
try {
  const { page } = app;
  const t0 = Date.now();
  await page.goto(app.url);
  await page.waitForFunction(() => !document.querySelector<HTMLButtonElement>('[data-testid="tool-run"]')?.disabled, null, { timeout: 30_000 });
  const usable = await page.evaluate(() => performance.now());
  console.log(`ui usable (default input loaded, Run enabled) ${usable.toFixed(0)} ms after navigation (${Date.now() - t0} ms wall; load average ${load()})`);
  await page.getByTestId('speed').selectOption('fast');
  await page.getByTestId('tool-run').click();

  if (tracing) {
    await openPanels(page);
    await page.waitForTimeout(2000);
    await traceLongTasks(page, 20_000);
  } else if (longMinutes > 0) {
    await openPanels(page);
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Performance.enable');
    for (let minute = 0; minute <= longMinutes; minute++) {
      if (minute > 0) await page.waitForTimeout(60_000);
      await cdp.send('HeapProfiler.collectGarbage');
      const { metrics } = await cdp.send('Performance.getMetrics');
      const heap = (metrics.find((m) => m.name === 'JSHeapUsedSize')?.value ?? 0) / 2 ** 20;
      const state = await page.getByTestId('run-state-state').textContent();
      console.log(`ui long run minute ${minute}: step ${await stepCount(page)} (${state}), page heap ${heap.toFixed(1)} MB, browser ${browserMemoryMb().toFixed(0)} MB (load average ${load()})`);
    }
  } else {
    await closePanels(page);
    await page.waitForTimeout(1500);
    const bare = await stepRate(page, 5000);
    await openPanels(page);
    await page.waitForTimeout(2000);
    const full = await stepRate(page, 5000);
    console.log(`ui worker steps/s: ${bare.toFixed(0)} with no panel, ${full.toFixed(0)} with every panel open (${((full / bare) * 100).toFixed(0)} %; load average ${load()})`);
    await measure(page, 'ground track + 3D + four live plots at full speed');
    const busy = busyCore();
    try {
      await page.waitForTimeout(1000);
      await measure(page, 'the same, one core busy elsewhere');
    } finally {
      busy.kill();
    }
  }
  await command(page, 'stop');
} finally {
  await app.close();
}
