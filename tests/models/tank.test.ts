/**
 * TankT1 against the Java reference traces (17_Tank): init from the XML values, and single
 * steps (time step, then the mesh's backward and forward pass) from trace point K-1 to K.
 */
import { OSK37_QUIRKS } from '../../worker/kernel/profile.js';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { BASE_VARIABLES, NO_BOUNDARY, type ModelContext } from '../../worker/kernel/model.js';
import { FluidPort } from '../../worker/kernel/ports.js';
import { SimLog, type LogMessage } from '../../worker/kernel/log.js';
import { TimeHandler } from '../../worker/kernel/time-handler.js';
import { TankT1 } from '../../worker/models/rocketpropulsion/tank-t1.js';
import { R_HELIUM } from '../../worker/physics/helium.js';
import { javaPowInt, javaPowSeries } from '../../worker/physics/java-pow.js';
import { loadTrace, traceArray, traceFields, traceNumber, type TraceCase } from '../helpers/trace.js';

const TANK = '17_Tank';
const DT = 2;
/** Mission start of both reference inputs, 2010-03-01T22:55:00Z, in epoch seconds. */
const START = 1267484100;
const PORTS = [
  'inputPortFuelPressureGas',
  'inputPortOxidizerPressureGas',
  'outputPortFuel',
  'outputPortOxidizer',
] as const;
const PORT_FIELDS = ['pressure', 'temperature', 'massflow', 'boundaryPressure', 'boundaryTemperature', 'boundaryMassflow'] as const;
/** Fields the time step writes (the mesh passes write the others). */
const TIME_STEP_FIELDS = [
  'YK', 'ZEITA', 'THEINB', 'THEINO', 'MPKTLB', 'MPKTLO', 'MAWGO', 'MTWGO', 'MAWGB', 'MTWGB',
  'MAWGOA', 'MTWGOA', 'MAWGBA', 'MTWGBA', 'MPHEBR', 'MPHEOX', 'MHEBRA', 'MHEOXA',
  'mfBoundFuelPress', 'mfBoundOxPress', 'pBoundFuelPress', 'pBoundOxPress',
];

type Fields = Record<string, unknown>;

function context(log = new SimLog()): ModelContext {
  return { time: new TimeHandler(), log, epsrel: 0.05, epsabs: 0.05, quirks: OSK37_QUIRKS, models: [] };
}

function newTank(log?: SimLog): TankT1 {
  const tank = new TankT1(TANK, context(log));
  for (const p of PORTS) (tank as unknown as Fields)[p] = new FluidPort(p, p.startsWith('input') ? 'PureGasPort' : 'PureLiquidPort');
  return tank;
}

function parseJavaValue(type: string, text: string): unknown {
  if (type === 'double[]') return text.split(' ').map(Number);
  if (type === 'java.lang.String') return text === 'null' ? null : text;
  return Number(text);
}

/** Trace fields of the tank that our class also has, as [field, value]. */
function sharedFields(which: TraceCase, point: string, tank: TankT1): [string, unknown][] {
  const out: [string, unknown][] = [];
  for (const [field, row] of traceFields(loadTrace(which), point, TANK)) {
    if (field in BASE_VARIABLES || !(field in tank) || (PORTS as readonly string[]).includes(field)) continue;
    out.push([field, parseJavaValue(row.type, row.value)]);
  }
  return out;
}

/** Sets the tank's fields (arrays in place) and its ports from a trace point. */
function loadState(which: TraceCase, point: string, tank: TankT1): void {
  const t = tank as unknown as Fields;
  for (const [field, value] of sharedFields(which, point, tank)) {
    if (Array.isArray(value)) (t[field] as number[]).splice(0, value.length, ...(value as number[]));
    else t[field] = value;
  }
  loadPorts(which, point, tank);
}

function loadPorts(which: TraceCase, point: string, tank: TankT1): void {
  const trace = loadTrace(which);
  for (const p of PORTS) {
    const port = (tank as unknown as Fields)[p] as FluidPort;
    for (const f of PORT_FIELDS) port[f] = traceNumber(trace, point, `${TANK}.${p}`, f);
  }
}

/** Every shared field (or the listed ones) equals the trace value bit for bit. */
function expectState(which: TraceCase, point: string, tank: TankT1, only?: readonly string[]): void {
  const t = tank as unknown as Fields;
  const fields = sharedFields(which, point, tank).filter(([f]) => !only || only.includes(f));
  if (only) expect(fields.map(([f]) => f).sort()).toEqual([...only].sort());
  for (const [field, value] of fields) expect(t[field], `${point} ${field}`).toEqual(value);
}

/** The 17_Tank block of the engine-on input, as name → text. */
function xmlVariables(): Map<string, string> {
  const path = fileURLToPath(new URL('../fixtures/engine-on/input.xml', import.meta.url));
  const xml = readFileSync(path, 'utf8');
  const block = /<model name="17_Tank"[\s\S]*?<\/model>/.exec(xml)![0];
  const vars = new Map<string, string>();
  for (const m of block.matchAll(/<variable name="(\w+)"[^>]*>([^<]*)<\/variable>/g)) vars.set(m[1]!, m[2]!.trim());
  return vars;
}

function tankFromXml(): TankT1 {
  const tank = newTank();
  const t = tank as unknown as Fields;
  for (const [name, text] of xmlVariables()) {
    const spec = TankT1.descriptor.variables[name] ?? BASE_VARIABLES[name]!;
    if (spec.type === 'double[]') (t[name] as number[]).splice(0, spec.length!, ...text.split(' ').map(Number));
    else t[name] = spec.type === 'String' ? text : Number(text);
  }
  return tank;
}

describe('TankT1 descriptor', () => {
  it('declares exactly the Java @Manipulatable/@Readable variables of TankT1', () => {
    const javaVars = [...traceFields(loadTrace('engine-on'), 'load', TANK)]
      .filter(([f, r]) => r.kind !== 'internal' && !(f in BASE_VARIABLES) && !(PORTS as readonly string[]).includes(f))
      .map(([f, r]) => `${f}:${r.kind}`)
      .sort();
    const ours = Object.entries(TankT1.descriptor.variables)
      .map(([f, s]) => `${f}:${s.access}`)
      .sort();
    expect(ours).toEqual(javaVars);
    expect(Object.keys(TankT1.descriptor.ports).sort()).toEqual([...PORTS].sort());
  });
});

describe('TankT1 init', () => {
  it('derives YK and the internal state from the XML exactly as the Java load point', () => {
    const tank = tankFromXml();
    tank.init();
    expectState('engine-on', 'load', tank);
    // Hand check: helium + vapour fill the oxidizer ullage at PTO (ideal gas, R = 2077 / 90.372).
    const y = tank.YK;
    expect((y[0]! * R_HELIUM + tank.MDO * 90.372) * 287.15 / y[2]!).toBeCloseTo(17.7e5, 6);
    expect(y[18]).toBeCloseTo(1.238 * (2066 - 1.979 * 287.15 - 4.826e-4 * 287.15 ** 2), 10);
  });

  it('scales the bar pressures again on a second init, as `call init` does in OSK', () => {
    const tank = tankFromXml();
    tank.init();
    tank.init();
    expect(tank.PTO).toBe(17.7e10);
    expect(tank.YK[3]).toBe(17.7e10);
    expect(tank.PENDBR).toBe(10e10);
  });
});

/** One reference step K: time step from K-1, then the mesh passes with the ports at K. */
function step(which: TraceCase, k: number, log?: SimLog): { tank: TankT1; back: number; iter: number; ts: number } {
  const tank = newTank(log);
  loadState(which, `step${k - 1}`, tank);
  const ts = tank.timeStep(START + DT * (k - 1), DT);
  expectState(which, `step${k}`, tank, TIME_STEP_FIELDS);
  loadPorts(which, `step${k}`, tank);
  const inlets = PORTS.slice(0, 2).map((p) => (tank as unknown as Fields)[p] as FluidPort);
  // The backward pass must write the boundaries itself.
  for (const p of inlets) p.setBoundary(null, 0, 0, 0);
  const back = tank.backIterStep();
  const iter = tank.iterationStep();
  return { tank, back, iter, ts };
}

describe('TankT1 steps against the engine-on trace', () => {
  for (const k of [1, 2, 3, 4, 5]) {
    it(`step ${k - 1} → ${k} reproduces the whole tank state and its port values`, () => {
      const { tank, back, iter, ts } = step('engine-on', k);
      expect([ts, back, iter]).toEqual([0, 0, 0]);
      expectState('engine-on', `step${k}`, tank);
      const trace = loadTrace('engine-on');
      for (const p of PORTS) {
        const port = (tank as unknown as Fields)[p] as FluidPort;
        for (const f of PORT_FIELDS) expect(port[f], `${p}.${f}`).toBe(traceNumber(trace, `step${k}`, `${TANK}.${p}`, f));
      }
      expect(tank.inputPortFuelPressureGas.boundaryFluid).toBe('Helium');
      expect(tank.outputPortOxidizer.fluid).toBe('N2O4');
    });
  }

  it('keeps the ullage an ideal gas and drains the liquids by the demanded flow (physics check)', () => {
    // Step 1 starts from a consistent state (init); later steps impose the regulator's pressure
    // on m, T, V (the overwrite quirk), so p·V = m·R·T then only holds to ~3e-4.
    const { tank } = step('engine-on', 1);
    const y = tank.YK;
    const pOx = ((y[0]! * R_HELIUM + tank.MDO * 90.372) * y[1]!) / y[2]!;
    const pFu = (y[10]! * R_HELIUM * y[11]!) / y[13]!;
    // The energy and volume equations keep p constant up to the RKF truncation error.
    expect(Math.abs(pOx / y[3]! - 1)).toBeLessThan(1e-7);
    expect(Math.abs(pFu / y[9]! - 1)).toBeLessThan(1e-7);
    const trace = loadTrace('engine-on');
    const before = traceArray(trace, 'step0', TANK, 'YK');
    // Helium flows in, and the demand reported upstream is that mass over dt.
    expect(y[0]).toBeGreaterThan(before[0]!);
    expect(tank.MPHEOX * DT).toBeCloseTo(y[0]! - before[0]!, 15);
    const expectedOx = before[18]! - DT * traceNumber(trace, 'step0', TANK, 'mfBoundOx');
    const expectedFu = before[19]! - DT * traceNumber(trace, 'step0', TANK, 'mfBoundFuel');
    expect(Math.abs(y[18]! / expectedOx - 1)).toBeLessThan(1e-15);
    expect(Math.abs(y[19]! / expectedFu - 1)).toBeLessThan(1e-15);
    // The ullage grows by the drained liquid volume (the liquid barely warms in one step).
    const rhoOx = 2066.0 - 1.979 * 287.15 - 4.826e-4 * 287.15 ** 2;
    expect((y[2]! - before[2]!) / ((DT * 4.544) / rhoOx)).toBeCloseTo(1, 5);
  });

  it('uses the first-step wall-mass rate quirk: previous masses 0 at ZEITA = −0.5', () => {
    const tank = newTank();
    loadState('engine-on', 'step0', tank);
    expect([tank.ZEITA, tank.MAWGOA, tank.MTWGBA]).toEqual([-0.5, 0, 0]);
    tank.timeStep(START, DT);
    // With M_prev = 0 the rate is ~M/1.27e9 s: the wall temperatures barely notice it.
    expect(tank.MAWGOA).toBeGreaterThan(9);
    expect(tank.ZEITA).toBe(START);
  });
});

describe('TankT1 without outflow (engine-off trace)', () => {
  it('stays exactly at rest and counts 0/0 flow errors as converged', () => {
    const { tank, iter } = step('engine-off-2012', 2);
    expectState('engine-off-2012', 'step2', tank);
    expect(tank.mfBoundFuelPress).toBe(0);
    expect(tank.mfinFPG).toBe(0);
    expect(iter).toBe(0);
  });

  it('works out the wetted areas again after a coefficient is set between steps', () => {
    // At rest England's six stages share one liquid, whose terms are worked out once a step.
    const tank = newTank();
    loadState('engine-off-2012', 'step2', tank);
    tank.timeStep(START + 2 * DT, DT);
    const before = tank.MAWGO;
    // level^0 = 1: the liquid-wetted outer wall grows by 0.1 m² above and below HGOX alike
    tank.oxCOutWSfc[0] += 0.1;
    tank.oxCOutWSfc2[0] += 0.1;
    tank.timeStep(START + 3 * DT, DT);
    expect((before - tank.MAWGO) / (0.1 * tank.FMAWO)).toBeCloseTo(1, 9);
  });

  it('asks for another pass when helium arrives that it did not ask for (x/0 = ∞)', () => {
    const tank = newTank();
    loadState('engine-off-2012', 'step2', tank);
    tank.inputPortOxidizerPressureGas.massflow = 1e-3;
    expect(tank.iterationStep()).toBe(-1);
  });
});

describe('TankT1 backIterStep', () => {
  it('rejects pressure and temperature requests on the liquid outlets but still passes the flows', () => {
    const messages: LogMessage[] = [];
    const log = new SimLog();
    log.addSink((m) => messages.push(m));
    const tank = newTank(log);
    loadState('engine-on', 'step3', tank);
    tank.outputPortFuel.boundaryPressure = 1e5;
    tank.outputPortOxidizer.boundaryTemperature = 300;
    tank.outputPortOxidizer.boundaryMassflow = 1.5;
    expect(tank.backIterStep()).toBe(1);
    expect(messages.map((m) => m.text)).toEqual([
      "Error! Comp. '17_Tank': Pressure request on output port fuel cannot be handled!",
      "Error! Comp. '17_Tank': Temp. request on output port oxidizer cannot be handled!",
    ]);
    expect(tank.mfBoundOx).toBe(1.5);
    expect(tank.inputPortOxidizerPressureGas.boundaryPressure).toBe(NO_BOUNDARY);
    expect(tank.inputPortOxidizerPressureGas.boundaryMassflow).toBe(tank.mfBoundOxPress);
  });
});

describe('javaPowSeries', () => {
  it('equals the sum of separately computed correctly rounded powers, bit for bit', () => {
    let seed = 12345;
    const rand = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
    for (let k = 0; k < 20000; k++) {
      const x = (rand() - 0.2) * 3;
      const c = Array.from({ length: 8 }, () => (rand() - 0.5) * 10 ** Math.floor(rand() * 6 - 3));
      let expected = 0;
      for (let i = 0; i < 8; i++) expected = expected + c[i]! * javaPowInt(x, i);
      expect(javaPowSeries(c, x)).toBe(expected);
    }
  });
});
