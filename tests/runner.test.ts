import { describe, expect, it } from 'vitest';
import { SimRunner, defaultScheduler } from '../worker/control/runner.js';
import type { RunnerStatus } from '../worker/control/run-control-types.js';
import { FakeSim, ManualScheduler, type FakeOptions } from './helpers/fake-sim.js';

/** A runner on a virtual clock where every step costs 1 ms. */
function setup(interval: number, pacing: 'realtime' | 'fast' = 'realtime', extra: FakeOptions = {}) {
  const sched = new ManualScheduler();
  const sim = new FakeSim({ onStep: () => (sched.time += 1), ...extra });
  sim.time.interval = interval;
  const runner = new SimRunner(sim, { pacing, scheduler: sched, chunkMs: 15, statusEveryMs: 100 });
  const statuses: RunnerStatus[] = [];
  runner.onStatus((s) => statuses.push(s));
  return { sched, sim, runner, statuses };
}

describe('SimRunner pacing', () => {
  it('at full speed steps in chunks bounded by chunkMs and yields between them', () => {
    const { sched, sim, runner } = setup(0);
    runner.run();
    expect(sim.state).toBe('RUNNING');
    expect(sim.steps).toBe(0);
    expect(sched.pending).toBe(1);
    sched.advance(0);
    expect(sim.steps).toBe(15);
    sched.advance(0);
    expect(sim.steps).toBe(30);
  });

  it("realtime honours the input's interval (ms per step), fast ignores it", () => {
    const a = setup(200);
    a.runner.run();
    a.sched.advance(1000);
    // Steps at t = 0, 200, ..., 1000.
    expect(a.sim.steps).toBe(6);
    a.sched.advance(4000);
    // 2 s steps every 200 ms.
    expect(a.runner.status.realTimeFactor).toBeCloseTo(10, 0);

    const b = setup(200, 'fast');
    b.runner.run();
    b.sched.advance(0);
    expect(b.sim.steps).toBe(15);
  });

  it('follows interval and pacing changes while running', () => {
    const { sched, sim, runner } = setup(200);
    runner.run();
    sched.advance(0);
    expect(sim.steps).toBe(1);
    sim.time.interval = 0;
    sched.advance(200);
    expect(sim.steps).toBeGreaterThan(15);
    sim.time.interval = 1000;
    const n = sim.steps;
    sched.advance(2000);
    expect(sim.steps - n).toBeLessThanOrEqual(3);
    runner.setPacing('fast');
    expect(runner.status.pacing).toBe('fast');
    sched.advance(0);
    expect(sim.steps - n).toBeGreaterThan(15);
  });

  it('drops a backlog instead of bursting after a long stall', () => {
    const { sched, sim, runner } = setup(100);
    runner.run();
    sched.advance(0);
    sched.time += 10_000; // the event loop was blocked for 10 s
    sched.advance(0);
    expect(sim.steps).toBeLessThan(5);
  });
});

describe('SimRunner state machine', () => {
  it('run → pause → resume → shutdown', () => {
    const { sched, sim, runner, statuses } = setup(0);
    expect(runner.status).toMatchObject({ state: 'NOT_RUNNING', steps: 0, pacing: 'realtime' });
    runner.run();
    sched.advance(0);
    runner.pause();
    expect(sim.state).toBe('PAUSED');
    expect(sched.pending).toBe(0);
    const held = sim.steps;
    sched.advance(1000);
    expect(sim.steps).toBe(held);
    runner.resume();
    sched.advance(0);
    expect(sim.steps).toBeGreaterThan(held);
    runner.shutdown();
    expect(sim.state).toBe('FINISHED');
    expect(sim.table.slice(-2)).toEqual(['end row', 'footer']);
    expect(sched.pending).toBe(0);
    expect(statuses.map((s) => s.state)).toEqual(expect.arrayContaining(['RUNNING', 'PAUSED', 'FINISHED']));
    expect(statuses.at(-1)).toMatchObject({ state: 'FINISHED', steps: sim.steps });
  });

  it('ignores transitions that do not apply to the state', () => {
    const { sched, sim, runner } = setup(0);
    runner.pause();
    runner.resume();
    expect(sim.state).toBe('NOT_RUNNING');
    runner.run();
    runner.run();
    runner.resume();
    expect(sched.pending).toBe(1);
    runner.pause();
    runner.pause();
    expect(sim.state).toBe('PAUSED');
    runner.shutdown();
    runner.shutdown();
    runner.run();
    runner.resume();
    expect(sim.state).toBe('FINISHED');
    expect(sched.pending).toBe(0);
  });

  it('shutdown before run finishes the table', () => {
    const { sim, runner } = setup(0);
    runner.shutdown();
    expect(sim.state).toBe('FINISHED');
    expect(sim.table).toEqual(['end row', 'footer']);
  });

  it('reports a run error in the status and stops stepping', () => {
    const { sched, sim, runner, statuses } = setup(0, 'realtime', { failAtStep: 4 });
    runner.run();
    sched.advance(0);
    sched.advance(0);
    expect(sim.state).toBe('FINISHED');
    expect(sim.steps).toBe(4);
    expect(sched.pending).toBe(0);
    expect(runner.status.error).toMatch(/00_HPBottle.*ptotal/);
    expect(statuses.at(-1)).toMatchObject({ state: 'FINISHED', error: runner.status.error });
  });

  it('a model bug (not an OskRunError) also ends the run with the table finished', () => {
    const { sched, sim, runner } = setup(0);
    runner.run();
    sim.step = () => {
      throw new TypeError("Cannot read properties of undefined (reading 'pressure')");
    };
    sched.advance(0);
    expect(runner.status).toMatchObject({ state: 'FINISHED', error: expect.stringContaining('pressure') });
    expect(sim.table.at(-1)).toBe('footer');
    expect(sched.pending).toBe(0);
  });

  it('reports the mission time of the clock', () => {
    const { sched, sim, runner } = setup(200);
    expect(runner.status.timeMs).toBe(Date.UTC(2010, 2, 1, 22, 55));
    runner.run();
    expect(runner.status.timeMs).toBe(Date.UTC(2010, 2, 1, 22, 55));
    sched.advance(400);
    expect(runner.status.timeMs).toBe(sim.frames.at(-1)!.timeMs);
    expect(runner.status.steps).toBe(3);
  });
});

describe('defaultScheduler', () => {
  it('runs soon and later tasks and cancels them', async () => {
    const s = defaultScheduler();
    const order: string[] = [];
    s.schedule(() => order.push('later'), 5);
    s.schedule(() => order.push('soon'), 0);
    s.schedule(() => order.push('cancelled'), 0)();
    await new Promise((r) => setTimeout(r, 30));
    expect(order).toEqual(['soon', 'later']);
    expect(s.now()).toBeGreaterThan(0);
  });
});
