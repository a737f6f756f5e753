// The Web Worker's message loop, run in Node: the same code the browser runs in its worker.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { SimToUi } from '../worker/protocol.js';
import { serveSimulator } from '../worker/sim-worker.js';

const xml = readFileSync(new URL('../work/Rocket-Stage-Simulation.xml', import.meta.url), 'utf8');

function start() {
  const got: SimToUi[] = [];
  const handle = serveSimulator((m) => got.push(m));
  const until = async (test: (m: SimToUi) => boolean, ms = 20_000) => {
    const t0 = Date.now();
    for (;;) {
      const m = got.find(test);
      if (m) return m;
      if (Date.now() - t0 > ms) throw new Error(`no such message; got ${[...new Set(got.map((x) => x.type))].join(', ')}`);
      await new Promise((r) => setTimeout(r, 5));
    }
  };
  return { got, handle, until };
}

describe('simulator worker loop', () => {
  it('loads, runs to a held step, batches telemetry, subscribes, and keeps a failed load harmless', async () => {
    const { got, handle, until } = start();
    handle({ type: 'load', xml, file: 'Rocket-Stage-Simulation.xml' });
    const loaded = (await until((m) => m.type === 'loaded')) as Extract<SimToUi, { type: 'loaded' }>;
    expect(loaded.columns.some((c) => c.header === '20_ENGINE-THRUST' && c.unit === 'N')).toBe(true);
    expect(loaded.instances.find((i) => i.name === '22_Structure')?.variables.some((v) => v.name === 'wQuat')).toBe(true);
    const width = loaded.columns.length;

    handle({ type: 'subscribe', instance: '22_Structure', variable: 'wQuat' });
    handle({ type: 'subscribe', instance: '22_Structure', variable: 'nonsense' });
    await until((m) => m.type === 'subscribed');
    expect(((await until((m) => m.type === 'subscribe-error')) as { message: string }).message).toBe('The field "nonsense" does not exist in class "org.opensimkit.models.structure.ScStructure"!');
    // A console subscription reaches the UI as well; a logged column is confirmed as it is.
    handle({ type: 'command', line: 'subscribe 22_Structure xQuat', id: 6 });
    handle({ type: 'subscribe', instance: '20_Engine', variable: 'thrust' });
    const subscribed = got.filter((m): m is Extract<SimToUi, { type: 'subscribed' }> => m.type === 'subscribed');
    expect(subscribed.map((m) => [m.instance, m.variable, m.column.header])).toEqual([
      ['22_Structure', 'wQuat', '22_STRUCTURE-WQUAT'],
      ['22_Structure', 'xQuat', '22_STRUCTURE-XQUAT'],
      ['20_Engine', 'thrust', '20_ENGINE-THRUST'],
    ]);

    handle({ type: 'set-pacing', pacing: 'fast' });
    handle({ type: 'stop-at', step: 40 });
    handle({ type: 'command', line: 'run', id: 7 });
    expect(await until((m) => m.type === 'reply' && m.id === 7)).toEqual({ type: 'reply', id: 7, text: '[RUN] Command successful: "run".', ok: true });
    await until((m) => m.type === 'status' && m.status.state === 'PAUSED');
    const batches = got.filter((m): m is Extract<SimToUi, { type: 'telemetry' }> => m.type === 'telemetry');
    // Steps 0…40, each once, in order, fewer messages than steps, every row two wider (the quaternion parts).
    expect(batches.flatMap((b) => [...b.steps])).toEqual(Array.from({ length: 41 }, (_, i) => i));
    expect(batches.length).toBeLessThan(41);
    for (const b of batches) {
      expect(b.width).toBe(width + 2);
      expect(b.values.length).toBe(b.rows * b.width);
    }
    const last = batches[batches.length - 1]!;
    const w = last.values[(last.rows - 1) * last.width + width]!;
    expect(Number.isFinite(w) && Math.abs(w) <= 1).toBe(true);
    handle({ type: 'command', line: 'get 22_Structure xQuat', id: 10 });
    const x = (await until((m) => m.type === 'reply' && m.id === 10)) as { text: string };
    expect(last.values[last.rows * last.width - 1]).toBe(Number(/== "(.*)"\.$/.exec(x.text)![1]));

    handle({ type: 'load', xml: xml.slice(0, 5000), file: 'broken.xml' });
    expect(((await until((m) => m.type === 'load-error')) as { message: string }).message).toMatch(/^broken\.xml:\d+: /);
    handle({ type: 'command', line: 'get 20_Engine thrust', id: 8 });
    const reply = (await until((m) => m.type === 'reply' && m.id === 8)) as { text: string; ok: boolean };
    expect(reply.ok).toBe(true);

    handle({ type: 'command', line: 'shutdown', id: 9 });
    await until((m) => m.type === 'status' && m.status.state === 'FINISHED');
    handle({ type: 'get-table' });
    const table = (await until((m) => m.type === 'table')) as { blob: Blob };
    const text = await table.blob.text();
    expect(text.split('\n')[7]).toMatch(/^Mission Time\t/);
    expect(text).toMatch(/\nEnd time: .*\nSimulation duration: .* \n$/);
  });

  it('answers a command when nothing is loaded', () => {
    const { got, handle } = start();
    handle({ type: 'command', line: 'run', id: 1 });
    expect(got).toEqual([{ type: 'reply', id: 1, text: 'No simulation is loaded.', ok: false }]);
  });
});
