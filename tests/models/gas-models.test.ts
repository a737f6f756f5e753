import { CORRECTED_QUIRKS, OSK37_QUIRKS, type Quirks } from '../../worker/kernel/profile.js';
import { describe, expect, it } from 'vitest';
import { BASE_VARIABLES, type Model, type ModelClass, type ModelContext } from '../../worker/kernel/model.js';
import { FluidPort } from '../../worker/kernel/ports.js';
import { SimLog } from '../../worker/kernel/log.js';
import { TimeHandler } from '../../worker/kernel/time-handler.js';
import { helium } from '../../worker/physics/helium.js';
import { HPBottleT1 } from '../../worker/models/rocketpropulsion/hp-bottle-t1.js';
import { PipeT1, frictionFactor } from '../../worker/models/rocketpropulsion/pipe-t1.js';
import { JunctionT1 } from '../../worker/models/rocketpropulsion/junction-t1.js';
import { FilterT1 } from '../../worker/models/rocketpropulsion/filter-t1.js';
import { PRegT1 } from '../../worker/models/rocketpropulsion/p-reg-t1.js';
import { SplitT1 } from '../../worker/models/rocketpropulsion/split-t1.js';
import {
  loadTrace,
  traceArray,
  traceFields,
  traceNumber,
  type Trace,
  type TraceCase,
} from '../helpers/trace.js';

const DT = 2;
/**
 * Relative tolerance. The operations are the Java ones in the same order, and most values agree
 * to the bit; the rest differ by 1-3 ulp because V8's Math.pow/exp/log/log10 are not always
 * correctly rounded while the JVM's intrinsics (as the trace shows) are.
 */
const TOL = 1e-12;

const INSTANCES: readonly (readonly [string, ModelClass])[] = [
  ['00_HPBottle', HPBottleT1],
  ['01_HPBottle', HPBottleT1],
  ['02_Pipe', PipeT1],
  ['03_Pipe', PipeT1],
  ['04_Junction', JunctionT1],
  ['05_Pipe', PipeT1],
  ['06_Filter', FilterT1],
  ['07_Pipe', PipeT1],
  ['08_PReg', PRegT1],
  ['09_Pipe', PipeT1],
  ['10_Split', SplitT1],
  ['11_Pipe', PipeT1],
  ['12_PReg', PRegT1],
  ['13_Pipe', PipeT1],
  ['14_Pipe', PipeT1],
  ['15_PReg', PRegT1],
  ['16_Pipe', PipeT1],
];

/** Trace fields that are kernel bookkeeping, not model state. */
const NOT_STATE = new Set([...Object.keys(BASE_VARIABLES), 'localNAckFlag']);
const PORT_FIELDS = [
  'fluid',
  'pressure',
  'temperature',
  'massflow',
  'boundaryFluid',
  'boundaryPressure',
  'boundaryTemperature',
  'boundaryMassflow',
] as const;

function context(log = new SimLog(), quirks: Quirks = OSK37_QUIRKS): ModelContext {
  return { time: new TimeHandler(), log, epsrel: 0.05, epsabs: 0.05, quirks, models: [] };
}

type Fields = Record<string, unknown>;

function create(cls: ModelClass, name: string, log?: SimLog, quirks?: Quirks): Model {
  const m = new cls(name, context(log, quirks));
  for (const p of Object.keys(cls.descriptor.ports)) (m as unknown as Fields)[p] = new FluidPort(`${name}.${p}`, 'PureGasPort');
  return m;
}

/** The model's own state fields in the trace (no ports, no kernel bookkeeping). */
function stateFields(t: Trace, point: string, name: string): [string, string][] {
  const out: [string, string][] = [];
  for (const [field, row] of traceFields(t, point, name)) {
    if (NOT_STATE.has(field) || row.value.startsWith('ref:')) continue;
    out.push([field, row.type]);
  }
  return out;
}

function setState(m: Model, t: Trace, point: string): void {
  const f = m as unknown as Fields;
  for (const [field, type] of stateFields(t, point, m.name)) {
    if (type === 'double[]') {
      const a = f[field] as number[];
      traceArray(t, point, m.name, field).forEach((v, i) => (a[i] = v));
    } else if (type === 'java.lang.String') {
      const v = traceFields(t, point, m.name).get(field)!.value;
      f[field] = v === 'null' ? null : v;
    } else {
      f[field] = traceNumber(t, point, m.name, field);
    }
  }
}

function setPorts(m: Model, cls: ModelClass, t: Trace, point: string): void {
  for (const p of Object.keys(cls.descriptor.ports)) {
    const port = (m as unknown as Fields)[p] as Fields;
    const inst = `${m.name}.${p}`;
    for (const field of PORT_FIELDS) {
      if (field === 'fluid' || field === 'boundaryFluid') {
        const v = traceFields(t, point, inst).get(field)!.value;
        port[field] = v === 'null' ? null : v;
      } else port[field] = traceNumber(t, point, inst, field);
    }
  }
}

function close(actual: unknown, expected: number, tol: number): boolean {
  if (Number.isNaN(expected)) return Number.isNaN(actual as number);
  if (actual === expected) return true;
  return Math.abs((actual as number) - expected) <= tol * Math.abs(expected);
}

/** Every mismatching field of the model and its ports against the trace point, as text. */
function mismatches(m: Model, cls: ModelClass, t: Trace, point: string, tol = TOL): string[] {
  const bad: string[] = [];
  const f = m as unknown as Fields;
  for (const [field, type] of stateFields(t, point, m.name)) {
    if (type === 'double[]') {
      const exp = traceArray(t, point, m.name, field);
      const act = f[field] as number[];
      exp.forEach((e, i) => {
        if (!close(act[i], e, tol)) bad.push(`${field}[${i}] ${act[i]} != ${e}`);
      });
    } else if (type === 'java.lang.String') {
      const v = traceFields(t, point, m.name).get(field)!.value;
      if (f[field] !== (v === 'null' ? null : v)) bad.push(`${field} ${String(f[field])} != ${v}`);
    } else if (!close(f[field], traceNumber(t, point, m.name, field), tol)) {
      bad.push(`${field} ${String(f[field])} != ${traceNumber(t, point, m.name, field)}`);
    }
  }
  for (const p of Object.keys(cls.descriptor.ports)) {
    const port = f[p] as Fields;
    for (const field of PORT_FIELDS) {
      const inst = `${m.name}.${p}`;
      if (field === 'fluid' || field === 'boundaryFluid') continue;
      const e = traceNumber(t, point, inst, field);
      if (!close(port[field], e, tol)) bad.push(`${inst}.${field} ${String(port[field])} != ${e}`);
    }
  }
  return bad;
}

/**
 * Replays one kernel step of one model from the state at `from`: its time step (with the port
 * values the step started from), then the backward and forward pass with the port values the
 * mesh iteration ended with. The last pass of a step overwrites everything earlier passes
 * wrote, so one pass reproduces the state at `to`.
 */
function replay(cls: ModelClass, name: string, t: Trace, from: string, to: string, withTimeStep: boolean): Model {
  const m = create(cls, name);
  setState(m, t, from);
  setPorts(m, cls, t, from);
  if (withTimeStep && cls.descriptor.timeStep) expect(m.timeStep(0, DT)).toBe(0);
  setPorts(m, cls, t, to);
  expect(m.backIterStep()).toBe(0);
  expect(m.iterationStep()).toBe(0);
  return m;
}

const STEPS: Record<TraceCase, readonly (readonly [string, string])[]> = {
  'engine-on': [
    ['step0', 'step1'],
    ['step1', 'step2'],
    ['step2', 'step3'],
    ['step3', 'step4'],
    ['step4', 'step5'],
  ],
  'engine-off-2012': [
    ['step0', 'step1'],
    ['step1', 'step2'],
    ['step4', 'step5'],
  ],
};

describe.each(['engine-on', 'engine-off-2012'] as const)('gas models vs the Java trace (%s)', (which) => {
  const t = loadTrace(which);

  it.each(INSTANCES)('%s: the initial boundary iteration (load → step0)', (name, cls) => {
    const m = replay(cls, name, t, 'load', 'step0', false);
    expect(mismatches(m, cls, t, 'step0')).toEqual([]);
  });

  for (const [from, to] of STEPS[which]) {
    it.each(INSTANCES)(`%s: ${from} → ${to}`, (name, cls) => {
      const m = replay(cls, name, t, from, to, true);
      expect(mismatches(m, cls, t, to)).toEqual([]);
    });
  }
});

describe('descriptors declare exactly the annotated Java fields', () => {
  const t = loadTrace('engine-on');
  const JAVA_TYPE: Record<string, string> = { double: 'double', 'double[]': 'double[]', 'java.lang.String': 'String', int: 'int' };
  it.each(INSTANCES)('%s', (name, cls) => {
    const declared: Record<string, string> = {};
    for (const [v, spec] of Object.entries(cls.descriptor.variables)) declared[v] = `${spec.access} ${spec.type}`;
    const fromTrace: Record<string, string> = {};
    for (const [field, row] of traceFields(t, 'load', name)) {
      if (row.kind === 'internal' || NOT_STATE.has(field) || field in cls.descriptor.ports) continue;
      fromTrace[field] = `${row.kind} ${JAVA_TYPE[row.type]}`;
    }
    expect(declared).toEqual(fromTrace);
    const m = create(cls, name) as unknown as Fields;
    for (const [field] of stateFields(t, 'load', name)) expect(field in m, field).toBe(true);
    for (const [v, spec] of Object.entries(cls.descriptor.variables))
      if (spec.type === 'double[]') expect((m[v] as number[]).length).toBe(spec.length);
  });
});

/** The reference XML values of the bottles and of pipes 02/03 (engine-on input.xml). */
function fromXml(m: Model): void {
  const f = m as unknown as Fields;
  if (m instanceof HPBottleT1) Object.assign(f, { mass: 28.0, volume: 0.135, specificHeatCapacity: 800.0, ptotal: 280.0, ttotal: 300.0, fluid: 'Helium' });
  else if (m instanceof PipeT1) {
    Object.assign(f, { length: 1.5, specificMass: 0.6, innerDiameter: 0.0085, specificHeatCapacity: 500.0, surfaceRoughness: 1e-6 });
    m.temperatures.fill(300.0);
  }
  m.init();
}

describe('mesh_2 (bottles, pipes 02/03, junction) run from the XML values with shared ports', () => {
  const t = loadTrace('engine-on');
  const names = ['00_HPBottle', '01_HPBottle', '02_Pipe', '03_Pipe', '04_Junction'] as const;
  const classes = [HPBottleT1, HPBottleT1, PipeT1, PipeT1, JunctionT1] as const;

  function build() {
    const [b0, b1, p2, p3, j] = names.map((n, i) => new classes[i]!(n, context())) as [
      HPBottleT1,
      HPBottleT1,
      PipeT1,
      PipeT1,
      JunctionT1,
    ];
    const link = (n: string) => new FluidPort(n, 'PureGasPort');
    b0.outputPort = p2.inputPort = link('00_PureGasDat');
    b1.outputPort = p3.inputPort = link('01_PureGasDat');
    p2.outputPort = j.inputPortLeft = link('02_PureGasDat');
    p3.outputPort = j.inputPortRight = link('03_PureGasDat');
    j.outputPort = link('04_PureGasDat');
    const models = [b0, b1, p2, p3, j];
    models.forEach(fromXml);
    return { models, b0, b1, j };
  }

  /** The mesh iteration of mesh_2 under the downstream demand (05_Pipe's) of the trace at `point`. */
  function iterate(models: Model[], out: FluidPort, point: string): void {
    const inst = '04_Junction.outputPort';
    out.setBoundary(
      traceFields(t, point, inst).get('boundaryFluid')!.value,
      traceNumber(t, point, inst, 'boundaryPressure'),
      traceNumber(t, point, inst, 'boundaryTemperature'),
      traceNumber(t, point, inst, 'boundaryMassflow'),
    );
    for (let pass = 0; pass < 20; pass++) {
      for (const m of [...models].reverse()) expect(m.backIterStep()).toBe(0);
      if (models.map((m) => m.iterationStep()).every((r) => r === 0)) return;
    }
    throw new Error('mesh_2 did not converge');
  }

  it('reproduces load, step0 and steps 1-5 and conserves the helium mass', () => {
    const { models, b0, b1, j } = build();
    const cls = (m: Model) => classes[names.indexOf(m.name as (typeof names)[number])]!;
    for (const m of models) expect(mismatches(m, cls(m), t, 'load').filter((s) => !s.includes('Port'))).toEqual([]);
    iterate(models, j.outputPort, 'step0');
    for (const m of models) expect(mismatches(m, cls(m), t, 'step0')).toEqual([]);

    const m0 = b0.mtotal + b1.mtotal;
    let delivered = 0;
    for (let k = 1; k <= 5; k++) {
      delivered += j.mfout * DT; // what left through the junction during step k
      const leaving = (b0.mftotal + b1.mftotal) * DT;
      const before = b0.mtotal + b1.mtotal;
      for (const m of models) if (cls(m).descriptor.timeStep) expect(m.timeStep(0, DT)).toBe(0);
      expect(Math.abs(before - (b0.mtotal + b1.mtotal) - leaving)).toBeLessThan(1e-15 * before);
      iterate(models, j.outputPort, `step${k}`);
      for (const m of models) expect(mismatches(m, cls(m), t, `step${k}`)).toEqual([]);
    }
    const drop = m0 - (b0.mtotal + b1.mtotal);
    expect(drop).toBeGreaterThan(0.1);
    expect(Math.abs(drop - delivered)).toBeLessThan(1e-12 * drop);
  });
});

describe('HPBottleT1', () => {
  const t = loadTrace('engine-on');

  it('time step 1 → 2 gives the Java ptotal, ttotal and twall', () => {
    const m = replay(HPBottleT1, '00_HPBottle', t, 'step1', 'step2', true) as HPBottleT1;
    for (const f of ['ptotal', 'ttotal', 'twall', 'mtotal', 'qHFlow'] as const)
      expect(close(m[f], traceNumber(t, 'step2', '00_HPBottle', f), TOL), f).toBe(true);
    // Expansion cools the gas; the wall has not yet felt the heat flow (one-step lag).
    expect(m.ttotal).toBeLessThan(traceNumber(t, 'step1', '00_HPBottle', 'ttotal'));
    expect(m.twall).toBe(traceNumber(t, 'step1', '00_HPBottle', 'twall'));
    expect(m.qHFlow).toBeGreaterThan(0);
  });

  it('the mass in the bottle agrees with the equation of state within the pressure search tolerance', () => {
    for (const point of ['step0', 'step5', 'step50', 'step150', 'step300']) {
      for (const name of ['00_HPBottle', '01_HPBottle']) {
        const p = traceNumber(t, point, name, 'ptotal');
        const mEos = helium(p, traceNumber(t, point, name, 'ttotal')).rho * traceNumber(t, point, name, 'volume');
        const m = traceNumber(t, point, name, 'mtotal');
        expect(Math.abs(mEos - m) / m).toBeLessThan(1e-3);
      }
    }
  });

  it('init again multiplies the pressure by 1e5 again (OSK 3.7)', () => {
    const m = create(HPBottleT1, 'b') as HPBottleT1;
    fromXml(m);
    expect(m.ptotal).toBe(280e5);
    expect(m.mftotal).toBe(0.01);
    m.init();
    expect(m.ptotal).toBe(280e10);
  });

  it('refuses a pressure or temperature demand', () => {
    const log = new SimLog();
    const seen: string[] = [];
    log.addSink((x) => seen.push(x.text));
    const m = create(HPBottleT1, '00_HPBottle', log) as HPBottleT1;
    m.outputPort.setBoundary('Helium', 1e5, -999999.99, 0.02);
    expect(m.backIterStep()).toBe(1);
    expect(m.mftotal).toBe(0.02);
    expect(seen).toEqual(["Error! Comp. '00_HPBottle': Pressure request on port 0 cannot be handled!"]);
  });
});

describe('PipeT1', () => {
  const t = loadTrace('engine-on');

  it('reports OSK\'s info line when its wall warms the gas by more than 10 K, in each such iteration', () => {
    const log = new SimLog('info');
    const seen: string[] = [];
    log.addSink((x) => seen.push(`${x.level} ${x.source}: ${x.text}`));
    const m = create(PipeT1, '05_Pipe', log) as PipeT1;
    Object.assign(m, { length: 2.5, specificMass: 0.6, innerDiameter: 0.0085, specificHeatCapacity: 500, surfaceRoughness: 1e-6 });
    m.temperatures.fill(400);
    m.init();
    m.inputPort.setOutput('Helium', 2e6, 250, 0.005);
    m.iterationStep();
    m.iterationStep();
    expect(m.tout - m.tin).toBeGreaterThan(10);
    expect(seen).toEqual(Array(2).fill("info 05_Pipe: Temp. change > 10 deg. in pipe '05_Pipe'"));
  });

  it('gets the friction factor and alfa of a repeated inlet again, OSK\'s line included, and follows a new roughness or length', () => {
    const pipe = (k: number, l: number, log = new SimLog()): PipeT1 => {
      const m = create(PipeT1, 'p', log, CORRECTED_QUIRKS) as PipeT1;
      Object.assign(m, { length: l, specificMass: 0.6, innerDiameter: 0.0085, specificHeatCapacity: 500, surfaceRoughness: k });
      m.temperatures.fill(300);
      m.init();
      m.inputPort.setOutput('Helium', 2e7, 290, 0.5);
      m.iterationStep();
      return m;
    };
    const log = new SimLog('info');
    const seen: string[] = [];
    log.addSink((x) => seen.push(x.text));
    const m = pipe(1e-6, 2.5, log);
    const first = [m.pout, m.tout, m.alfa];
    m.iterationStep();
    expect([m.pout, m.tout, m.alfa]).toEqual(first);
    // Re ≈ 4e6 is clamped, and said so in each iteration
    expect(seen).toEqual(Array(2).fill('Re number exceeding upper limit'));
    m.surfaceRoughness = 1e-4;
    m.iterationStep();
    expect(m.pout).toBe(pipe(1e-4, 2.5).pout);
    expect(m.pout).not.toBe(first[0]);
    m.length = 1;
    m.iterationStep();
    expect(m.alfa).toBe(pipe(1e-4, 1).alfa);
    expect(m.alfa).not.toBe(first[2]);
  });

  it.each(['02_Pipe', '05_Pipe', '09_Pipe', '16_Pipe'])('%s pressure drop at step 3 is the Java one', (name) => {
    const m = replay(PipeT1, name, t, 'step2', 'step3', true) as PipeT1;
    const javaDrop = traceNumber(t, 'step3', name, 'pin') - traceNumber(t, 'step3', name, 'pout');
    expect(javaDrop).toBeGreaterThan(100);
    // One ulp of pout is ~1e-12 of the drop.
    expect(Math.abs(m.pin - m.pout - javaDrop) / javaDrop).toBeLessThan(1e-10);
    // Darcy-Weisbach with the inlet state: Δp = λ·(l/d)·ρ·v²/2.
    const he = helium(m.pin, m.tin);
    const v = m.mfin / (he.rho * 3.1415 * m.innerDiameter ** 2 / 4);
    const re = (v * m.innerDiameter) / he.nue;
    const dw = (frictionFactor(re, m.surfaceRoughness) * (m.length / m.innerDiameter) * he.rho * v * v) / 2;
    expect(Math.abs(dw - javaDrop) / javaDrop).toBeLessThan(1e-12);
  });

  it('friction factor: 64/Re up to Re ≈ 1035, Colebrook with absolute roughness above', () => {
    expect(frictionFactor(0.5, 1e-6)).toBe(0);
    expect(frictionFactor(1000, 1e-6)).toBe(0.064);
    expect(frictionFactor(1040, 1e-6)).not.toBe(64 / 1040);
    for (const re of [3000, 1e4, 1e5, 1e6]) {
      const la = frictionFactor(re, 1e-6);
      const colebrook = -2 * Math.log10(1e-6 / 3.71 + 2.51 / (re * Math.sqrt(la)));
      expect(Math.abs(1 / Math.sqrt(la) - colebrook) / colebrook).toBeLessThan(1e-5);
    }
  });

  it('time step marches from the last outlet temperature (OSK 3.7) and cools the wall', () => {
    const m = create(PipeT1, 'p') as PipeT1;
    Object.assign(m, { innerDiameter: 0.01, length: 1, specificMass: 1, specificHeatCapacity: 500, alfa: 100, tstatin: 290 });
    m.temperatures.fill(300);
    m.init();
    m.inputPort.setOutput('Helium', 1e6, 280, 0.01);
    m.timeStep(0, 2);
    const q0 = (100 * 3.1415 * 0.01 * 1 * (300 - 290)) / 10;
    expect(m.qHFlow[0]).toBe(q0);
    expect(m.temperatures[0]).toBe(300 - (q0 * 2) / (0.1 * 500));
    expect(m.tstatin).toBeGreaterThan(290);
  });
});

describe('FilterT1, PRegT1, JunctionT1, SplitT1 special cases', () => {
  it('filter: init converts bar again on a second call; the time step takes a tenth of the iteration heat', () => {
    const m = create(FilterT1, 'f') as FilterT1;
    Object.assign(m, { innerDiameter: 0.04, length: 0.1, specificMass: 3, specificHeatCapacity: 500, temperature: 300, referencePressureLoss: 0.4, referenceMassFlow: 0.1 });
    m.init();
    expect(m.referencePressureLoss).toBe(40000);
    m.inputPort.setOutput('Helium', 2.8e7, 290, 0.02);
    m.iterationStep();
    expect(m.pout).toBe(2.8e7 - 8000);
    const qIter = m.qHFlow;
    expect(qIter).toBeGreaterThan(0);
    m.timeStep(0, 2);
    expect(m.qHFlow).toBe(qIter / 10);
    m.init();
    expect(m.referencePressureLoss).toBe(4e9);
  });

  it('regulator without flow shows the constant term as outlet pressure', () => {
    const m = create(PRegT1, 'r') as PRegT1;
    m.pcoeff.splice(0, 4, 24.10245, 0.4462006, -1.84912e-3, 2.580329e-6);
    m.inputPort.setOutput('Helium', 2.8e7, 300, 0);
    m.iterationStep();
    expect(m.pout).toBe(24.10245e5);
    expect(m.outputPort.massflow).toBe(0);
  });

  it('regulator heats helium by −JKC·Δp before the housing exchange', () => {
    const m = create(PRegT1, 'r') as PRegT1;
    Object.assign(m, { innerDiameter: 0.014, length: 0.1, mass: 2.6, specificHeatCapacity: 900, temperature: 300 });
    m.pcoeff.splice(0, 4, 18.8, 0, 0, 0);
    m.inputPort.setOutput('Helium', 60e5, 300, 0.01);
    m.iterationStep();
    expect(m.pout).toBe(18.8e5);
    // JKC(60 bar, 300 K) between the 40 and 80 bar nodes ≈ −0.06 K/bar → about +2.5 K.
    expect(m.tstatin - 300).toBeGreaterThan(2.4);
    expect(m.tstatin - 300).toBeLessThan(2.6);
    expect(m.tout).toBeLessThan(m.tstatin); // the 300 K housing cools the heated gas
  });

  it('junction: first a fixed 0.1 split step, then secant steps, while the pressures differ ≥ 5000 Pa', () => {
    const m = create(JunctionT1, 'j') as JunctionT1;
    m.init();
    m.inputPortLeft.setOutput('Helium', 1.0e6 + 10000, 300, 0.01);
    m.inputPortRight.setOutput('Helium', 1.0e6, 310, 0.03);
    expect(m.iterationStep()).toBe(-1);
    expect(m.splitfactor).toBe(0.6);
    expect(m.outputPort.temperature).toBe((300 * 0.01 + 310 * 0.03) / 0.04);
    m.inputPortLeft.pressure = 1.0e6 + 6000;
    expect(m.iterationStep()).toBe(-1);
    expect(m.splitfactor).toBe(0.6 + (6000 * (0.6 - 0.5)) / (10000 - 6000));
    m.inputPortLeft.pressure = 1.0e6 + 4999;
    expect(m.iterationStep()).toBe(0);
    m.outputPort.setBoundary('Helium', -999999.99, -999999.99, 0.1);
    expect(m.backIterStep()).toBe(0);
    expect(m.inputPortLeft.boundaryMassflow).toBe(0.1 * m.splitfactor);
    expect(m.inputPortRight.boundaryMassflow).toBe(0.1 * (1 - m.splitfactor));
  });

  it('split: flows in the ratio of the demands, NaN when both demands are 0 (OSK 3.7)', () => {
    const m = create(SplitT1, 's') as SplitT1;
    m.outputPortLeft.setBoundary('Helium', -999999.99, -999999.99, 0.03);
    m.outputPortRight.setBoundary('Helium', -999999.99, -999999.99, 0.01);
    expect(m.backIterStep()).toBe(0);
    expect(m.inputPort.boundaryMassflow).toBe(0.04);
    expect(m.inputPort.boundaryPressure).toBe(-999999.99);
    m.inputPort.setOutput('Helium', 6e6, 300, 0.02);
    m.iterationStep();
    expect(m.mfoutLeft).toBe(0.02 * (0.03 / 0.04));
    expect(m.outputPortRight.massflow).toBe(0.02 * (0.01 / 0.04));
    m.outputPortLeft.boundaryMassflow = 0;
    m.outputPortRight.boundaryMassflow = 0;
    m.backIterStep();
    m.iterationStep();
    expect(m.mfoutLeft).toBeNaN();
  });
});
