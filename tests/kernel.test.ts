import { beforeEach, describe, expect, it } from 'vitest';
import { calls, TEST_PROFILE, type Diverger, type Recorder } from './helpers/test-models.js';
import { loadSimulation, type Simulation } from '../worker/kernel/simulation.js';
import { OskRunError } from '../worker/kernel/errors.js';
import { SimLog, type LogMessage } from '../worker/kernel/log.js';

function system(models: string, extra = '', log = '<entry model="B" variable="value" format="%6.6f"/>', factor = 1): string {
  return `<?xml version="1.0"?>
<OpenSimKitConfigFile>
  <system>
    <systemDescription><variable name="systemDescription">kernel test</variable></systemDescription>
    <timeHandler>
      <variable name="simulatedMissionTimeString">2010-03-01T22:55:00.000+0000</variable>
      <variable name="interval">0</variable>
      <variable name="stepSize">2000</variable>
    </timeHandler>
  </system>
  <models>${models}</models>
  ${extra}
  <logOutput start="0" end="1" factor="${factor}" delimiter="\\t">
    <entry model="timeHandler" variable="simulatedMissionTime" header="Mission Time" format="%1$tFT%1$tH:%1$tM:%1$tS.%1$tL"/>
    ${log}</logOutput>
</OpenSimKitConfigFile>`;
}

function load(xml: string, messages: LogMessage[] = []): { sim: Simulation; table: () => string } {
  const log = new SimLog('info');
  log.addSink((m) => messages.push(m));
  const sim = loadSimulation(xml, 'test.xml', { log, now: () => 0, profile: TEST_PROFILE });
  let text = '';
  sim.onTable((c) => {
    text += c;
  });
  return { sim, table: () => text };
}

const recorders = `
  <model name="C" class="test.Recorder"/>
  <model name="A" class="test.Recorder"/>
  <model name="B" class="test.Recorder"/>`;

beforeEach(() => {
  calls.length = 0;
});

describe('SeqModSim step order', () => {
  it('time steps alphabetically, then regulation steps, then the mesh backward and forward', () => {
    const meshes = `<meshes><mesh name="m" level="top"><model>C</model><model>A</model><model>B</model></mesh></meshes>`;
    const { sim } = load(system(recorders, meshes));
    sim.start();
    expect(calls).toEqual(['B.back', 'A.back', 'C.back', 'C.iter', 'A.iter', 'B.iter']);
    calls.length = 0;
    sim.step();
    const t0 = Date.UTC(2010, 2, 1, 22, 55) / 1000;
    expect(calls).toEqual([
      `A.timeStep(${t0},2)`,
      `B.timeStep(${t0},2)`,
      `C.timeStep(${t0},2)`,
      'A.regulStep',
      'B.regulStep',
      'C.regulStep',
      'B.back',
      'A.back',
      'C.back',
      'C.iter',
      'A.iter',
      'B.iter',
    ]);
    calls.length = 0;
    sim.step();
    expect(calls[0]).toBe(`A.timeStep(${t0 + 2},2)`);
  });

  it('runs a sub-mesh fully inside the backward pass and skips it in the forward pass', () => {
    const meshes = `<meshes>
      <mesh name="top" level="top"><model>A</model><mesh>sub</mesh><model>C</model></mesh>
      <mesh name="sub" level="sub"><model>B</model></mesh></meshes>`;
    const { sim } = load(system(recorders, meshes));
    sim.start();
    expect(calls).toEqual(['C.back', 'B.back', 'B.iter', 'A.back', 'A.iter', 'C.iter']);
  });

  it('repeats the passes while a model answers -1', () => {
    const models = recorders.replace('<model name="A" class="test.Recorder"/>', '<model name="A" class="test.Recorder"><variable name="againPasses">2</variable></model>');
    const meshes = `<meshes><mesh name="m" level="top"><model>A</model><model>B</model></mesh></meshes>`;
    const { sim } = load(system(models, meshes));
    sim.start();
    calls.length = 0;
    sim.step();
    expect(calls.filter((c) => c === 'A.iter')).toHaveLength(3);
    expect(calls.filter((c) => c === 'B.back')).toHaveLength(3);
    expect(sim.meshPasses()).toEqual([3]);
  });

  it('gives up after 20 passes with an error message, and the run goes on', () => {
    const models = recorders.replace('<model name="A" class="test.Recorder"/>', '<model name="A" class="test.Recorder"><variable name="againPasses">50</variable></model>');
    const meshes = `<meshes><mesh name="m" level="top"><model>A</model></mesh></meshes>`;
    const messages: LogMessage[] = [];
    const { sim } = load(system(models, meshes), messages);
    sim.start();
    sim.step();
    expect(sim.meshPasses()).toEqual([20]);
    expect(messages.some((m) => m.level === 'error' && m.text.includes("Maximum number of iterations of mesh 'm' exceeded"))).toBe(true);
    sim.step();
    expect(sim.steps).toBe(2);
  });

  it('ends the run on a hard iteration error, with the table finished', () => {
    const models = recorders.replace('<model name="A" class="test.Recorder"/>', '<model name="A" class="test.Recorder"><variable name="failIteration">true</variable></model>');
    const meshes = `<meshes><mesh name="m" level="top"><model>A</model></mesh></meshes>`;
    const { sim, table } = load(system(models, meshes));
    sim.start();
    expect(() => sim.step()).toThrow(OskRunError);
    expect(sim.state).toBe('FINISHED');
    expect(table()).toMatch(/\nEnd time: .*\nSimulation duration: .*\n$/);
  });
  it('ends the run with an error naming the model when a model throws inside a sub-mesh', () => {
    const models = recorders.replace('<model name="B" class="test.Recorder"/>', '<model name="B" class="test.Recorder"><variable name="throwIteration">true</variable></model>');
    const meshes = `<meshes>
      <mesh name="top" level="top"><model>A</model><mesh>sub</mesh><model>C</model></mesh>
      <mesh name="sub" level="sub"><model>B</model></mesh></meshes>`;
    const { sim, table } = load(system(models, meshes));
    expect(() => sim.start()).toThrow("Model 'B' failed in the initial iteration: boom");
    expect(sim.state).toBe('FINISHED');
    const again = load(system(models.replace('<variable name="throwIteration">true</variable>', ''), meshes));
    again.sim.start();
    (again.sim.instances.get('B')!.target as { throwIteration: boolean }).throwIteration = true;
    let error: unknown;
    try {
      again.sim.step();
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(OskRunError);
    expect((error as OskRunError).model).toBe('B');
    expect((error as Error).message).toBe("Model 'B' failed in step 1: boom");
    expect(again.sim.state).toBe('FINISHED');
    expect(again.table()).toMatch(/\nEnd time: .*\nSimulation duration: .*\n$/);
    expect(table()).toMatch(/\nEnd time: /);
  });
});

describe('provider/subscriber table', () => {
  const models = `
    <model name="P" class="test.Provider"/>
    <model name="A_Sub" class="test.Subscriber"/>
    <model name="Z_Sub" class="test.Subscriber"/>
    <model name="B" class="test.Recorder"/>`;
  const ps = `<providerSubscriberTable>
      <entry name="e1"><provider model="P" variable="count"/><subscriber model="A_Sub" variable="inCount"/><subscriber model="Z_Sub" variable="inCount"/></entry>
      <entry name="e2"><provider model="P" variable="vec"/><subscriber model="A_Sub" variable="inVec"/><subscriber model="Z_Sub" variable="inVec"/></entry>
    </providerSubscriberTable>`;

  it('shares arrays by reference after the first copy and copies scalars after the time steps', () => {
    const { sim } = load(system(models, ps));
    const get = (m: string, v: string) => sim.read(m, v) as number;
    sim.start();
    sim.step();
    // Step 1: nothing copied before the time steps yet.
    expect([get('A_Sub', 'seenCount'), get('Z_Sub', 'seenCount')]).toEqual([0, 0]);
    expect(sim.read('A_Sub', 'inVec')).toBe(sim.read('P', 'vec'));
    sim.step();
    // A_Sub runs before P: one step behind for both. Z_Sub runs after P: the scalar is one
    // step behind, but the shared array already holds this step's value.
    expect([get('A_Sub', 'seenCount'), get('A_Sub', 'seenVec0')]).toEqual([1, 1]);
    expect([get('Z_Sub', 'seenCount'), get('Z_Sub', 'seenVec0')]).toEqual([1, 2]);
  });

  it('rejects an entry whose provider and subscriber arrays differ in length', () => {
    const bad = ps.replace('<subscriber model="Z_Sub" variable="inVec"/>', '<subscriber model="Z_Sub" variable="inVec3"/>');
    expect(() => load(system(models, bad))).toThrow(/test\.xml:\d+: entry "e2": provider array has length 2, subscriber array 3/);
  });

  it('rejects an entry whose provider and subscriber types differ', () => {
    const bad = ps.replace('<provider model="P" variable="vec"/>', '<provider model="P" variable="count"/>');
    expect(() => load(system(models, bad))).toThrow(/test\.xml:\d+: entry "e2": provider P\.count is double, subscriber A_Sub\.inVec is double\[\]/);
  });
});

describe('result table rows', () => {
  it('writes the 1970 row, a row every factor steps, the end row and the footer', () => {
    const { sim, table } = load(system(recorders, '', '<entry model="B" variable="value" format="%6.6f"/>', 10));
    sim.start();
    for (let i = 0; i < 25; i++) sim.step();
    sim.finish();
    const lines = table().split('\n');
    expect(lines[7]).toBe('Mission Time\tB-VALUE');
    expect(lines.slice(8, 12)).toEqual([
      '1970-01-01T00:00:00.000\t0.000000',
      '2010-03-01T22:55:20.000\t0.000000',
      '2010-03-01T22:55:40.000\t0.000000',
      '2010-03-01T22:55:50.000\t0.000000',
    ]);
    expect(lines[12]).toBe('');
    expect(lines[13]).toMatch(/^End time: /);
    expect(lines[14]).toMatch(/^Simulation duration: .* $/);
  });
});

describe('non-finite states', () => {
  const models = `<model name="D" class="test.Diverger"><variable name="nanAtStep">5</variable></model><model name="S" class="test.Sink"/>`;
  const conn = `<connections><connection name="c" class="org.opensimkit.ports.AnalogPort"><from model="D" port="out"/><to model="S" port="in"/></connection></connections>`;

  it('stops with an error naming the model and variable, the table ending at the last finite step', () => {
    const { sim, table } = load(system(models, conn, '<entry model="D" variable="x" format="%6.6f"/>'));
    sim.start();
    let error: unknown;
    try {
      for (let i = 0; i < 10; i++) sim.step();
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(OskRunError);
    expect((error as OskRunError).model).toBe('D');
    expect((error as OskRunError).variable).toBe('x');
    expect((error as Error).message).toMatch(/Model 'D': variable x became NaN in step 5/);
    const rows = table().split('\n').slice(8);
    expect(rows.slice(0, 6)).toEqual([
      '1970-01-01T00:00:00.000\t0.000000',
      '2010-03-01T22:55:02.000\t1.500000',
      '2010-03-01T22:55:04.000\t3.000000',
      '2010-03-01T22:55:06.000\t4.500000',
      '2010-03-01T22:55:08.000\t6.000000',
      // The end row repeats the last finite state, as a stop after step 4 would.
      '2010-03-01T22:55:08.000\t6.000000',
    ]);
    expect(rows[6]).toBe('');
    expect(sim.state).toBe('FINISHED');
  });

  it('finds exactly the doubles Number.isFinite refuses (the probe does not call it)', () => {
    const values: unknown[] = [NaN, Infinity, -Infinity, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE, -0, 0, 1.5, null, undefined, '5', true, {}, [], 10n];
    for (const value of values) {
      const messages: LogMessage[] = [];
      const { sim } = load(system(models, conn, '<entry model="D" variable="x" format="%6.6f"/>'), messages);
      sim.start();
      sim.step();
      (sim.instances.get('D')!.target as Diverger).x = value as number;
      sim.finish();
      const flagged = messages.some((m) => m.level === 'warn' && /variable x is .* at the end/.test(m.text));
      expect(flagged, String(value)).toBe(!Number.isFinite(value));
    }
  });

  it('rejects a model whose needed port is left unconnected', () => {
    expect(() => load(system(models, ''))).toThrow(/test\.xml:\d+: model "D": port "out" \(AnalogPort\) is not connected/);
  });
});

describe('telemetry subscriptions', () => {
  const models = `<model name="D" class="test.Diverger"><variable name="nanAtStep">5</variable></model><model name="S" class="test.Sink"/><model name="P" class="test.Provider"/><model name="B" class="test.Recorder"/>`;
  const conn = `<connections><connection name="c" class="org.opensimkit.ports.AnalogPort"><from model="D" port="out"/><to model="S" port="in"/></connection></connections>`;
  const xml = system(models, conn, '<entry model="D" variable="x" format="%6.6f"/>');
  /** Copies of every frame's values (the frame's buffer is reused). */
  const record = (sim: Simulation) => {
    const frames: number[][] = [];
    sim.onFrame((f) => frames.push([f.step, ...f.values]));
    return frames;
  };

  it('frames carry the subscribed values after the logged ones, from the next frame on', () => {
    const { sim } = load(xml);
    const layouts: string[][] = [];
    sim.onLayout((c) => layouts.push(c.map((x) => x.header)));
    const frames = record(sim);
    expect(sim.telemetryColumns).toEqual(sim.columns);
    expect(sim.subscribe('P', 'count')).toEqual({ header: 'P-COUNT', model: 'P', variable: 'count' });
    expect(sim.subscribe('D.out', 'analogValue')).toEqual({ header: 'D.OUT-ANALOGVALUE', model: 'D.out', variable: 'analogValue' });
    (sim.instances.get('B')!.target as Recorder).failIteration = true;
    sim.subscribe('B', 'failIteration');
    sim.start();
    sim.step();
    sim.step();
    // Mid-run: the frame buffers grow, the next frame has the extra value.
    expect(sim.subscribe('timeHandler', 'integrationSteps')).toEqual({ header: 'TIMEHANDLER-INTEGRATIONSTEPS', model: 'timeHandler', variable: 'integrationSteps' });
    sim.step();
    sim.step();
    expect(layouts).toEqual([
      ['Mission Time', 'D-X', 'P-COUNT'],
      ['Mission Time', 'D-X', 'P-COUNT', 'D.OUT-ANALOGVALUE'],
      ['Mission Time', 'D-X', 'P-COUNT', 'D.OUT-ANALOGVALUE', 'B-FAILITERATION'],
      ['Mission Time', 'D-X', 'P-COUNT', 'D.OUT-ANALOGVALUE', 'B-FAILITERATION', 'TIMEHANDLER-INTEGRATIONSTEPS'],
    ]);
    const t = (s: number) => Date.UTC(2010, 2, 1, 22, 55, 2 * s);
    // [step, mission time, D.x, P.count, D.out.analogValue, B.failIteration (1 = true), integrationSteps]
    expect(frames).toEqual([
      [0, 0, 0, 0, 0, 1],
      [1, t(1), 1.5, 1, 1.5, 1],
      [2, t(2), 3, 2, 3, 1],
      [3, t(3), 4.5, 3, 4.5, 1, 3],
      [4, t(4), 6, 4, 6, 1, 4],
    ]);
  });

  it('a second subscription to a column returns it and changes nothing', () => {
    const { sim } = load(xml);
    const first = sim.subscribe('P', 'count');
    const columns = sim.telemetryColumns;
    let changes = 0;
    sim.onLayout(() => changes++);
    expect(sim.subscribe('P', 'count')).toBe(first);
    expect(sim.subscribe('D', 'x')).toBe(sim.columns[1]);
    expect(sim.telemetryColumns).toBe(columns);
    expect(changes).toBe(0);
  });

  it.each([
    ['Q', 'count', 'The instance "Q" is unknown!'],
    ['P', 'counts', 'The field "counts" does not exist in class "test.Provider"!'],
    ['P', 'toString', 'The field "toString" does not exist in class "test.Provider"!'],
    ['P', 'vec', 'The field "vec" of class "test.Provider" is an array; only scalar fields can be subscribed to!'],
    ['P', 'description', 'The field "description" of class "test.Provider" is not numeric (String) and cannot be subscribed to!'],
  ])('refuses %s.%s', (instance, variable, message) => {
    const { sim } = load(xml);
    let changes = 0;
    sim.onLayout(() => changes++);
    expect(() => sim.subscribe(instance, variable)).toThrow(new Error(message));
    expect(sim.telemetryColumns).toEqual(sim.columns);
    expect(changes).toBe(0);
  });

  it('leaves the result table as it is, also its end row after a state turns non-finite', () => {
    const run = (subscribe: boolean) => {
      const { sim, table } = load(xml);
      const frames = record(sim);
      if (subscribe) sim.subscribe('P', 'count');
      sim.start();
      for (let i = 0; i < 2; i++) sim.step();
      if (subscribe) sim.subscribe('D.out', 'analogValue');
      expect(() => {
        for (let i = 0; i < 10; i++) sim.step();
      }).toThrow(/variable x became NaN in step 5/);
      return { table: table(), frames };
    };
    const plain = run(false);
    const subscribed = run(true);
    expect(subscribed.table).toBe(plain.table);
    expect(plain.table.split('\n').slice(12, 14)).toEqual(['2010-03-01T22:55:08.000\t6.000000', '2010-03-01T22:55:08.000\t6.000000']);
    // Frames of steps 0–4 (step 5 failed): the logged prefix is the same in both runs.
    expect(subscribed.frames.map((f) => f.slice(0, 3))).toEqual(plain.frames);
    expect(subscribed.frames.map((f) => f.length)).toEqual([4, 4, 4, 5, 5]);
  });
});
