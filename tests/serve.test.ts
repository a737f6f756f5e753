import { OSK37_PROFILE } from '../worker/kernel/profile.js';
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { connect } from 'node:net';
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { MAX_PAYLOAD, startServer, type ServeOptions, type SimServer } from '../src/server/serve.js';
import { PACKET_TYPE_TM } from '../worker/telemetry/packet.js';
import { APID_LAYOUT, APID_ROW } from '../worker/telemetry/frames.js';
import { FakeSim } from './helpers/fake-sim.js';
import { loadSimulation } from '../worker/kernel/simulation.js';
import { FIXTURES, MJD_PIN, ROOT, tempDir } from './helpers/cli.js';
import { SimClient } from './helpers/ws-client.js';

const MISSION_START = Date.UTC(2010, 2, 1, 22, 55, 0);

describe('osk-sim --serve (the built CLI)', () => {
  it('serves two clients, survives a hostile frame, and shuts down cleanly', async () => {
    const out = join(tempDir(), 'serve.txt');
    const args = [join(FIXTURES, 'engine-on/input.xml'), out, '--serve', '--port', '0', '--fast', '--physics', 'osk-3.7', '--set', MJD_PIN];
    const child = spawn(process.execPath, [join(ROOT, 'bin/osk-sim.mjs'), ...args], { cwd: ROOT });
    let stderr = '';
    const port = await new Promise<number>((resolve, reject) => {
      child.stderr.on('data', (d: Buffer) => {
        stderr += d.toString();
        const m = /serving on ws:\/\/127\.0\.0\.1:(\d+)\//.exec(stderr);
        if (m) resolve(Number(m[1]));
      });
      child.on('exit', () => reject(new Error(`osk-sim exited: ${stderr}`)));
    });
    const exited = new Promise<number | null>((r) => child.on('exit', (code) => r(code)));
    const a = new SimClient(`ws://127.0.0.1:${port}/`);
    const b = new SimClient(`ws://127.0.0.1:${port}/`);
    await Promise.all([a.opened, b.opened]);

    // The layout comes first: the table's columns.
    await b.until(() => b.events.length > 0);
    const layout = b.events[0]!;
    expect(layout.kind).toBe('layout');
    if (layout.kind === 'layout') {
      expect(layout.columns[0]).toMatchObject({ header: 'Mission Time', model: 'timeHandler', variable: 'simulatedMissionTime' });
      expect(layout.columns[1]).toMatchObject({ header: '00_HPBOTTLE-PTOTAL', model: '00_HPBottle', variable: 'ptotal' });
    }

    expect((await a.command('run')).reply).toBe('[RUN] Command successful: "run".');
    await b.until(() => b.frames.length > 50);
    // Commands never wait for the run: answered within 50 ms at full speed.
    const times: number[] = [];
    for (let i = 0; i < 5; i++) {
      const r = await b.command('get timeHandler integrationSteps');
      expect(r.reply).toMatch(/^\[GET\] Command successful \("get"\): timeHandler\.integrationSteps == "\d+"\.$/);
      times.push(r.ms);
    }
    expect(Math.min(...times)).toBeLessThan(50);

    // A frame over maxPayload closes that client only.
    a.ws.send('x'.repeat(MAX_PAYLOAD + 1));
    expect(await a.closed).toBe(1009);
    const seen = b.frames.length;
    await b.until(() => b.frames.length > seen + 20);
    expect((await b.command('get 00_HPBottle mass')).reply).toBe('[GET] Command successful ("get"): 00_HPBottle.mass == "28.0".');

    expect((await b.command('shutdown')).reply).toMatch(/^\[SHUTDOWN\] Command successful/);
    expect(await b.closed).toBe(1001);
    expect(await exited).toBe(0);

    // Every packet valid TM; the simulated time is the mission time of each step.
    for (const c of [a, b]) {
      expect(c.invalid).toEqual([]);
      expect(new Set(c.packets.map((p) => p.type))).toEqual(new Set([PACKET_TYPE_TM]));
      expect(new Set(c.packets.map((p) => p.apid))).toEqual(new Set([APID_LAYOUT, APID_ROW]));
      const frames = c.frames.filter((f) => f.step > 0);
      expect(frames.length).toBeGreaterThan(10);
      for (const f of frames) {
        expect(f.timeMs).toBe(MISSION_START + 2000 * f.step);
        expect(f.values[0]).toBe(f.timeMs);
      }
      const steps = c.frames.map((f) => f.step);
      expect(steps).toEqual([...steps].sort((x, y) => x - y));
      const rows = c.packets.filter((p) => p.apid === APID_ROW).map((p) => p.sequence);
      expect(rows).toEqual(rows.map((_, i) => rows[0]! + i));
    }
    const table = readFileSync(out, 'utf8');
    expect(table).toMatch(/Simulation duration:/);
  });
});

describe('startServer', () => {
  let server: SimServer | undefined;
  const logs: string[] = [];
  afterEach(async () => {
    server?.shutdown();
    await server?.closed;
    server = undefined;
    logs.length = 0;
  });
  type Extra = Partial<Pick<ServeOptions, 'allowedOrigins' | 'maxBufferedBytes' | 'pacing'>> & { sim?: FakeSim };
  const start = async ({ sim = new FakeSim(), ...extra }: Extra = {}) => {
    server = await startServer(sim, { host: '127.0.0.1', port: 0, pacing: 'fast', log: (l) => logs.push(l), ...extra });
    return { sim, url: `ws://127.0.0.1:${server.port}/` };
  };

  it('a subscription sends every client a new layout, then rows with the extra column', async () => {
    const sim = loadSimulation(readFileSync(join(FIXTURES, 'engine-on/input.xml'), 'utf8'), 'input.xml', { sets: [MJD_PIN], profile: OSK37_PROFILE });
    server = await startServer(sim, { host: '127.0.0.1', port: 0, pacing: 'fast', log: (l) => logs.push(l) });
    const url = `ws://127.0.0.1:${server.port}/`;
    const a = new SimClient(url);
    const b = new SimClient(url);
    await Promise.all([a.opened, b.opened]);
    await b.until(() => b.events.length > 0);
    const logged = sim.columns.length;
    const layouts = (c: SimClient) => c.events.flatMap((e) => (e.kind === 'layout' ? [e] : []));

    // Before the run: the layout comes before the reply.
    expect((await a.command('subscribe 22_Structure wQuat')).reply).toBe('[SUBSCRIBE] Command successful ("subscribe"): 22_Structure.wQuat is sent with every step.');
    expect(layouts(a).map((l) => l.columns.length)).toEqual([logged, logged + 1]);
    expect(layouts(a)[1]!.columns[logged]).toEqual({ header: '22_STRUCTURE-WQUAT', model: '22_Structure', variable: 'wQuat' });
    expect((await a.command('subscribe 22_Structure wQuat')).reply).toMatch(/^\[SUBSCRIBE\] Command successful/);
    expect((await a.command('subscribe 22_Structure fluid')).reply).toBe('[SUBSCRIBE] Error: The field "fluid" does not exist in class "org.opensimkit.models.structure.ScStructure"!');
    expect(layouts(a)).toHaveLength(2);

    await a.command('run');
    await a.until(() => a.frames.length > 20);
    // While running: from another client, with a unit.
    expect((await b.command('subscribe 00_HPBottle.outputPort pressure')).reply).toMatch(/^\[SUBSCRIBE\] Command successful/);
    await a.until(() => layouts(a).length === 3);
    await a.until(() => a.events.at(-1)!.kind === 'frame');
    await a.command('stop');
    await a.until(() => a.frames.at(-1)?.step === sim.steps);

    for (const c of [a, b]) {
      const versions = layouts(c).map((l) => l.version);
      expect(new Set(versions).size).toBe(versions.length);
      expect(layouts(c).at(-1)!.columns.slice(logged)).toEqual([
        { header: '22_STRUCTURE-WQUAT', model: '22_Structure', variable: 'wQuat' },
        { header: '00_HPBOTTLE.OUTPUTPORT-PRESSURE', model: '00_HPBottle.outputPort', variable: 'pressure', unit: 'Pa' },
      ]);
      // Every row is as wide as the layout sent before it, and carries that layout's version.
      let layout = layouts(c)[0]!;
      for (const e of c.events) {
        if (e.kind === 'layout') layout = e;
        else {
          expect(e.version).toBe(layout.version);
          expect(e.frame.values.length).toBe(layout.columns.length);
        }
      }
      expect(c.frames.filter((f) => f.values.length === logged + 2).length).toBeGreaterThan(0);
    }
    const last = a.frames.at(-1)!;
    const get = async (line: string) => Number(/== "(.*)"\.$/.exec((await a.command(line)).reply)![1]);
    expect(last.values[logged]).toBe(await get('get 22_Structure wQuat'));
    expect(last.values[logged + 1]).toBe(await get('get 00_HPBottle.outputPort pressure'));
    expect(last.values[1]).toBe(await get('get 00_HPBottle ptotal'));
    expect(Math.abs(last.values[logged]!)).toBeLessThanOrEqual(1);
    expect(last.values[logged + 1]).toBeGreaterThan(1e5);
  });

  it('checks the Origin of browser clients', async () => {
    const { url } = await start({ allowedOrigins: ['https://osk.example.org/'] });
    const origins = ['http://localhost:5173', 'http://127.0.0.1:4173', `http://localhost:${server!.port}`, 'https://OSK.example.org'];
    for (const origin of origins) {
      const c = new SimClient(url, { Origin: origin });
      await c.opened;
      c.ws.close();
    }
    const plain = new SimClient(url);
    await plain.opened;
    await expect(new SimClient(url, { Origin: 'http://evil.example' }).opened).rejects.toThrow('HTTP 403');
    await expect(new SimClient(url, { Origin: 'http://localhost:8080' }).opened).rejects.toThrow('HTTP 403');
    expect(logs.some((l) => l.includes('refused a client from origin http://evil.example'))).toBe(true);
  });

  // A client that takes every row of a full-speed FakeSim (a million steps a second) falls behind
  // and is dropped, as documented; these clients ask for fewer rows so that only the command counts.
  const fewRows = (url: string) => `${url}?rate=100`;

  it('disconnect closes that client only and the run goes on', async () => {
    const { url, sim } = await start();
    const a = new SimClient(fewRows(url));
    const b = new SimClient(fewRows(url));
    await Promise.all([a.opened, b.opened]);
    await a.command('run');
    expect((await a.command('disconnect')).reply).toBe('[DISCONNECT] Command successful: "disconnect".');
    expect(await a.closed).toBe(1000);
    const n = sim.steps;
    await b.until(() => sim.steps > n + 10);
    expect(sim.state).toBe('RUNNING');
    expect((await b.command('stop')).reply).toBe('[STOP] Command successful: "stop".');
  });

  it('a binary frame from a client closes it', async () => {
    const { url } = await start();
    const c = new SimClient(url);
    await c.opened;
    c.ws.send(new Uint8Array(30));
    expect(await c.closed).toBe(1003);
  });

  it('drops a client that stops reading, and keeps serving the others', async () => {
    // 4 KiB frames every millisecond: 4 MB/s fills a socket that nobody reads within seconds.
    // The 4 MiB budget is a second of frames: a reading client that the loaded machine stalls
    // for a few hundred milliseconds (realtime pacing then catches up in a burst) stays.
    const sim = new FakeSim({ width: 500 });
    sim.time.interval = 1;
    const { url } = await start({ maxBufferedBytes: 4 * 1024 * 1024, sim, pacing: 'realtime' });
    const good = new SimClient(url);
    await good.opened;
    // A raw WebSocket handshake, then never read again.
    const slow = connect(server!.port, '127.0.0.1');
    await new Promise<void>((r) => slow.once('connect', () => r()));
    slow.write(
      'GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n' +
        'Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n',
    );
    slow.pause();
    await good.command('run');
    await good.until(() => logs.some((l) => l.includes('does not keep up')), 20_000);
    slow.destroy();
    expect(logs.filter((l) => l.includes('does not keep up'))).toHaveLength(1);
    const n = good.frames.length;
    await good.until(() => good.frames.length > n + 100);
    expect((await good.command('get 00_HPBottle mass')).reply).toMatch(/^\[GET\] Command successful/);
  }, 30_000);

  it('shutdown from one client finishes the table and closes every client', async () => {
    const { url, sim } = await start();
    const a = new SimClient(fewRows(url));
    const b = new SimClient(fewRows(url));
    await Promise.all([a.opened, b.opened]);
    await a.command('run');
    await b.until(() => b.frames.length > 5);
    expect((await b.command('shutdown')).reply).toMatch(/^\[SHUTDOWN\] Command successful/);
    expect(await Promise.all([a.closed, b.closed])).toEqual([1001, 1001]);
    expect(await server!.closed).toBe(0);
    expect(sim.state).toBe('FINISHED');
    expect(sim.table.at(-1)).toBe('footer');
  });
});
