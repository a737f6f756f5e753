import { describe, expect, it } from 'vitest';
import { FluidPort } from '../../worker/kernel/ports.js';
import { ENGINE_OFF_THRUST, Engine } from '../../worker/models/rocketpropulsion/engine.js';
import { LOWER_STRATOSPHERE_P0_KPA, OSK37_LOWER_STRATOSPHERE_P0_KPA, nasaAtmosphere, type AmbientState } from '../../worker/physics/atmosphere.js';
import { IO as JAVA_POW_IO, javaPow, javaPowFromBase, newJavaPowBase, setJavaPowBase } from '../../worker/physics/java-pow.js';
import { loadTrace, traceNumber } from '../helpers/trace.js';
import { expectState, loadState, testContext } from './propulsion-chain.js';

const rel = (a: number, b: number) => Math.abs(a - b) / Math.abs(b);

function makeEngine(): Engine {
  return Object.assign(new Engine('20_Engine', testContext()), {
    inputPortFuel: new FluidPort('fuel', 'PureLiquidPort'),
    inputPortOxidizer: new FluidPort('ox', 'PureLiquidPort'),
  });
}

/** What Engine.timeStep sets on the burning path (the iteration then overwrites the inflows). */
const TIME_STEP_FIELDS = ['localtime', 'thrust', 'OF', 'cstar', 'k', 'pe', 'pc', 'cf', 'ISP', 'Ta', 'pa', 'rhoa', 'thrustVector'];
/** What it leaves alone when a propellant flow is zero. */
const UNTOUCHED_WHEN_OFF = ['ISP', 'pc', 'pe', 'k', 'Ta', 'pa', 'rhoa', 'pin0', 'pin1'] as const;

describe('javaPow (Java Math.pow, correctly rounded)', () => {
  it('gives the Java 17 HotSpot Math.pow results where V8 Math.pow is one ulp off', () => {
    // [x, y, Java Math.pow(x, y)], from a Java harness over 200 000 sampled inputs.
    const javaCases: [number, number, number][] = [
      // the Engine's (pe/pc)^((κ−1)/κ) in step 4
      [856.2519858059917 / 1749744.2358849572, (1.2625798316510428 - 1) / 1.2625798316510428, 0.20489852715781284],
      [0.2532328201293945, -9.773587584495544, 675693.2883099263],
      [2.853646120404096e56, 0.526029109954834, 4.979478652608475e29],
      [3.7640732526779175, 6, 2844.1231667196585],
      [0.00005608278512954712, 0.42351217865943913, 0.015833522757494934],
      [1.000000110969901, -416665.1964187622, 0.9548153642563496],
    ];
    for (const [x, y, java] of javaCases) expect(javaPow(x, y), `${x}^${y}`).toBe(java);
  });

  it('is exact where the result is representable and follows Math.pow at the special values', () => {
    expect(javaPow(2, 10)).toBe(1024);
    expect(javaPow(0.25, -1.5)).toBe(8);
    expect(javaPow(81, 0.25)).toBe(3);
    // 0.1 is slightly above 1/10, and Java agrees that the result rounds up.
    expect(javaPow(1e10, 0.1)).toBe(10.000000000000002);
    expect(javaPow(-2, 3)).toBe(-8);
    expect(javaPow(-2, -2)).toBe(0.25);
    for (const [x, y] of [[-2, 0.5], [0, -1], [0, 2.5], [NaN, 0], [1, NaN], [Infinity, -1], [1e300, 3], [2, 1e-300]]) {
      expect(javaPow(x!, y!), `${x}^${y}`).toBe(Math.pow(x!, y!));
    }
  });

  it('gives the same bits from a stored base (its logarithm taken once) for every exponent', () => {
    const base = newJavaPowBase();
    const xs = [0.3, 0.0042, 1.7, 1, 0, -2, 2 ** -1001, 2 ** 1001, NaN, Infinity, ...Array.from({ length: 300 }, (_, i) => 1e-4 * 1.1 ** i)];
    const ys = [2, 0, 1, 0.5, -0.5, -1.5, 3, -2, 1 / 3, -1 - 1 / 1.2, 0.1667, NaN, Infinity, -Infinity, 1e-300, 800, -800];
    for (const x of xs) {
      base[0] = x;
      setJavaPowBase(base);
      for (const y of ys) {
        JAVA_POW_IO[1] = y;
        javaPowFromBase(base);
        expect(Object.is(JAVA_POW_IO[0], javaPow(x, y)), `${x}^${y}`).toBe(true);
      }
    }
  });
});

describe('NASA atmosphere fit', () => {
  const at = (h: number, osk37 = true): AmbientState => {
    const out = { Ta: NaN, pa: NaN, rhoa: NaN };
    expect(nasaAtmosphere(h, out, osk37)).toBe(true);
    return out;
  };

  it('matches the three curve fits, evaluated independently (Python/libm)', () => {
    const cases: [number, number, number, number][] = [
      [0, 15.04, 101493.44845410142, 1.2275199342947973],
      [5000, -17.410000000000004, 54169.57583733044, 0.7382887077541809],
      [11000, -56.35, 22734.909933285515, 0.365513491549274],
      [20000, -56.46, 5507.872467941543, 0.08859607008043116],
      [25000, -56.46000000000001, 2476.2573858995183, 0.03983147289180615],
    ];
    for (const [h, ta, pa, rho] of cases) {
      const a = at(h);
      expect(rel(a.Ta, ta), `Ta(${h})`).toBeLessThan(1e-15);
      expect(rel(a.pa, pa), `pa(${h})`).toBeLessThan(1e-13);
      expect(rel(a.rhoa, rho), `rhoa(${h})`).toBeLessThan(1e-13);
    }
  });

  it('is physically sensible: sea level near the standard atmosphere, layers nearly continuous', () => {
    const sl = at(0);
    expect(rel(sl.pa, 101325)).toBeLessThan(2e-3);
    expect(rel(sl.rhoa, 1.225)).toBeLessThan(3e-3);
    expect(rel(at(11000).pa, at(11000.001).pa)).toBeLessThan(5e-3);
    expect(rel(at(24999.999).pa, at(25000).pa)).toBeLessThan(2e-2);
  });

  it('uses the 22.56 kPa lower-stratosphere constant under osk-3.7, the NASA page\'s 22.65 kPa otherwise', () => {
    expect(OSK37_LOWER_STRATOSPHERE_P0_KPA).toBe(22.56);
    expect(LOWER_STRATOSPHERE_P0_KPA).toBe(22.65);
    // 22.56·exp(1.73 − 0.000157·20000) kPa; the NASA page's 22.65 gives 5529.85 Pa.
    expect(rel(at(20000).pa, 22.56 * Math.exp(-1.41) * 1000)).toBeLessThan(1e-13);
    expect(at(20000, false).pa).toBeCloseTo(5529.85, 1);
  });

  it('puts negative altitudes into the troposphere and rejects only NaN', () => {
    expect(at(-500).Ta).toBe(15.04 - 0.00649 * -500);
    const out = { Ta: 1, pa: 2, rhoa: 3 };
    expect(nasaAtmosphere(NaN, out, true)).toBe(false);
    expect(out).toEqual({ Ta: 1, pa: 2, rhoa: 3 });
  });
});

describe('Engine time step against the Java trace (engine-on)', () => {
  const t = loadTrace('engine-on');

  // The engine's inflows in step K are the valve outputs the valves' time steps of step K write;
  // they equal the port values at the end of step K-1 (same control value, same tank pressure),
  // except in step 1, where the valves still pass their inflow (checked in control.test.ts).
  for (const k of [1, 2, 3, 4, 5]) {
    it(`step ${k}: thrust, c*, κ, pe, cf, ISP and the atmosphere are the Java values bit for bit`, () => {
      const e = makeEngine();
      loadState(e, t, `step${k - 1}`, '20_Engine');
      loadState(e.inputPortFuel, t, `step${k - 1}`, '20_Engine.inputPortFuel');
      loadState(e.inputPortOxidizer, t, `step${k - 1}`, '20_Engine.inputPortOxidizer');
      expect(e.timeStep(0, 2)).toBe(0);
      expectState(e, t, `step${k}`, '20_Engine', TIME_STEP_FIELDS);
    });
  }

  it('step 1 gives 23000.78268010651 N from 2.995 / 4.544 kg/s at 18.201 / 16.7912 bar', () => {
    const e = makeEngine();
    e.init();
    e.alt = 600000;
    e.inputPortFuel.setOutput('MON3', 1820100, 289.75, 2.995);
    e.inputPortOxidizer.setOutput('N2O4', 1679120, 287.15, 4.544);
    e.timeStep(0, 2);
    expect(e.thrust).toBe(23000.78268010651);
    expect(e.thrustVector).toEqual([23000.78268010651, 1, 0, 0]);
    expect(e.pc).toBe(1749610);
    expect(e.OF).toBe(4.544 / 2.995);
    expect(e.Ta).toBe(1662.79);
    // thrust = ṁ·c*·η_c*·cf·η_cf and ISP = c*·η_c*·cf·η_cf/g
    expect(rel(e.thrust, 7.539 * e.cstar * 0.94 * e.cf * 0.99)).toBeLessThan(1e-15);
    expect(rel(e.ISP, e.thrust / 7.539 / 9.81)).toBeLessThan(1e-15);
  });
});

describe('nozzle exit pressure (Newton on x = pe/pc)', () => {
  const areaRatioOf = (x: number, k: number) =>
    Math.pow(2 / (k + 1), 1 / (k - 1)) *
    Math.pow((k + 1) / (k - 1), -0.5) *
    Math.pow(x, -1 / k) *
    Math.pow(1 - Math.pow(x, (k - 1) / k), -0.5);

  it('lands on the isentropic area-ratio root (found here by bisection) despite the derivative bug', () => {
    const t = loadTrace('engine-on');
    const k = traceNumber(t, 'step1', '20_Engine', 'k');
    const pc = traceNumber(t, 'step1', '20_Engine', 'pc');
    // ε(x) falls monotonically on (0, 1); bisect ε(x) = 100.
    let lo = 1e-9;
    let hi = 0.5;
    for (let i = 0; i < 200; i++) {
      const mid = 0.5 * (lo + hi);
      if (areaRatioOf(mid, k) > 100) lo = mid;
      else hi = mid;
    }
    const e = makeEngine();
    const pe = e.newton(k, 100, pc);
    expect(pe).toBe(traceNumber(t, 'step1', '20_Engine', 'pe'));
    expect(e.pe).toBe(pe);
    // Newton stops once a step is ≤ 1e-5 in x (x ≈ 4.9e-4), here after 3 steps, 6e-7 short of the root.
    expect(rel(pe / pc, lo)).toBeLessThan(1e-6);
  });

  it('falls back to pe = 100 Pa when a Newton step goes negative (pc = 1 bar: x0 = 0.01 overshoots)', () => {
    const e = makeEngine();
    expect(rel(e.newton(1.2625798316510428, 100, 1e5), 100)).toBeLessThan(1e-15);
  });

  it('at sea level that 100 Pa exit pressure means flow separation, so cf = 1 (OSK 3.7 quirk)', () => {
    const e = makeEngine();
    e.init();
    e.alt = 0;
    e.inputPortFuel.setOutput('MON3', 1e5, 290, 1);
    e.inputPortOxidizer.setOutput('N2O4', 1e5, 290, 1.5);
    e.timeStep(0, 2);
    expect(e.pe).toBeLessThan(0.4 * e.pa);
    expect(e.cf).toBe(1);
    expect(rel(e.thrust, 2.5 * e.cstar * 0.94 * 0.99)).toBeLessThan(1e-15);
  });
});

describe('engine off: the 100 N placeholder (OSK 3.7 quirk)', () => {
  it('engine-off-2012 step 1: zero inflows give the Java state bit for bit', () => {
    const t = loadTrace('engine-off-2012');
    const e = makeEngine();
    loadState(e, t, 'step0', '20_Engine');
    loadState(e.inputPortFuel, t, 'step0', '20_Engine.inputPortFuel');
    loadState(e.inputPortOxidizer, t, 'step0', '20_Engine.inputPortOxidizer');
    e.timeStep(0, 2);
    expectState(e, t, 'step1', '20_Engine', [...TIME_STEP_FIELDS, 'mfin0', 'mfin1', 'requestedFuelFlow', 'requestedOxFlow']);
  });

  it('after a burn (engine-on step 250 → zero flow) the placeholder fields are as at step 300; ISP, pc, pe, κ and the atmosphere keep their values', () => {
    const t = loadTrace('engine-on');
    const e = makeEngine();
    loadState(e, t, 'step250', '20_Engine');
    const before = UNTOUCHED_WHEN_OFF.map((f) => e[f]);
    e.inputPortFuel.setOutput('MON3', 1.88e6, 290, 0);
    e.inputPortOxidizer.setOutput('N2O4', 1.77e6, 287, 0.01);
    const vector = e.thrustVector;
    e.thrustVector[3] = 7;
    expect(e.timeStep(0, 2)).toBe(0);
    expectState(e, t, 'step300', '20_Engine', ['thrust', 'OF', 'cstar', 'cf']);
    expect(e.thrust).toBe(ENGINE_OFF_THRUST);
    expect(UNTOUCHED_WHEN_OFF.map((f) => e[f])).toEqual(before);
    // Written in place, all four (OSK writes index 2 twice and never 3, which stays 0 from init:
    // thrustVector is readable only, so nothing else can change index 3).
    expect(e.thrustVector).toBe(vector);
    expect(e.thrustVector).toEqual([100, 1, 0, 0]);
    expect(e.mfin0).toBe(0);
    expect(e.requestedOxFlow).toBe(0.01);
  });

  it('a flow of exactly 0.0 is needed: 1e-300 kg/s already burns', () => {
    const e = makeEngine();
    e.alt = 600000;
    e.inputPortFuel.setOutput('MON3', 1.8e6, 290, 1e-300);
    e.inputPortOxidizer.setOutput('N2O4', 1.7e6, 287, 1e-300);
    e.timeStep(0, 2);
    expect(e.OF).toBe(1);
    expect(e.cstar).toBeGreaterThan(1000);
    expect(e.thrust).toBeLessThan(1e-290);
  });
});

describe('Engine init, backward and forward iteration', () => {
  it('init resets localtime and writes thrustVector [0, 1, 0, 0] into the same array', () => {
    const e = makeEngine();
    const v = e.thrustVector;
    v.splice(0, 4, 5, 6, 7, 8);
    e.localtime = 3;
    e.init();
    expect(e.localtime).toBe(0);
    expect(e.thrustVector).toBe(v);
    expect(v).toEqual([0, 1, 0, 0]);
  });

  it('before the first step the backward pass demands the ignition flows; later the requested ones', () => {
    const e = makeEngine();
    Object.assign(e, { ingnitionFuelFlow: 2.995, ingnitionOxidizerFlow: 4.544, requestedFuelFlow: 1, requestedOxFlow: 2 });
    e.init();
    expect(e.backIterStep()).toBe(0);
    const f = e.inputPortFuel;
    const o = e.inputPortOxidizer;
    expect([f.boundaryFluid, f.boundaryPressure, f.boundaryTemperature, f.boundaryMassflow]).toEqual(['Fuel', -999999.99, -999999.99, 2.995]);
    expect([o.boundaryFluid, o.boundaryPressure, o.boundaryTemperature, o.boundaryMassflow]).toEqual(['Oxidizer', -999999.99, -999999.99, 4.544]);
    e.localtime = 0.5;
    e.requestedFuelFlow = 1;
    e.backIterStep();
    expect(f.boundaryMassflow).toBe(1);
    expect(e.requestedOxFlow).toBe(4.544);
  });

  it('the forward pass converges when both inflows are within 0.005 kg/s of the demand, else demands them and returns -1', () => {
    const e = makeEngine();
    e.requestedFuelFlow = 3;
    e.requestedOxFlow = 4.5;
    e.inputPortFuel.setOutput('MON3', 1.8e6, 290, 3.0049);
    e.inputPortOxidizer.setOutput('N2O4', 1.7e6, 287, 4.4951);
    expect(e.iterationStep()).toBe(0);
    expect([e.pin0, e.tin0, e.mfin0, e.pin1, e.tin1, e.mfin1]).toEqual([1.8e6, 290, 3.0049, 1.7e6, 287, 4.4951]);
    expect(e.requestedFuelFlow).toBe(3);
    e.inputPortOxidizer.massflow = 4.512;
    expect(e.iterationStep()).toBe(-1);
    expect([e.requestedFuelFlow, e.requestedOxFlow]).toEqual([3.0049, 4.512]);
    expect(e.iterationStep()).toBe(0);
  });
});
