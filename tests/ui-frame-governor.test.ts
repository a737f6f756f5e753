/** The Sweep panel's frame governor: fewer workers while the page misses frames, more when it keeps up. */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { FrameGovernor } from '../src/app/frame-governor.js';

let pending: ((now: number) => void) | null = null;
let cancelled = 0;
vi.stubGlobal('requestAnimationFrame', (cb: (now: number) => void) => {
  pending = cb;
  return 1;
});
vi.stubGlobal('cancelAnimationFrame', () => {
  cancelled++;
  pending = null;
});

/** Delivers frames every `interval` ms from `t` for `ms` ms; returns the time reached. */
function frames(t: number, interval: number, ms: number): number {
  for (const end = t + ms; t < end; t += interval) pending!(t);
  return t;
}

afterEach(() => {
  pending = null;
});

describe('FrameGovernor', () => {
  it('steps down one worker per slow window, to one at least, and back up one per fluid window', () => {
    const raised: number[] = [];
    const g = new FrameGovernor(4, () => raised.push(g.active));
    expect(g.active).toBe(4);
    let t = frames(0, 16.7, 600);
    expect(g.active).toBe(4);
    // 20 frames/s: one worker fewer each half second, never below one.
    t = frames(t, 50, 600);
    expect(g.active).toBe(3);
    t = frames(t, 50, 3000);
    expect(g.active).toBe(1);
    // 45 frames/s lies between the thresholds: no change.
    t = frames(t, 22, 2000);
    expect(g.active).toBe(1);
    expect(raised).toEqual([]);
    // 60 frames/s: back up, and each raise is announced so idle workers get cases.
    t = frames(t, 16.7, 3000);
    expect(g.active).toBe(4);
    expect(raised).toEqual([2, 3, 4]);
    g.dispose();
    expect(pending).toBeNull();
    expect(cancelled).toBe(1);
  });
});
