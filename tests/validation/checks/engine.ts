/**
 * The Engine model driven directly under `corrected` at the stage's nominal feed (2.995 kg/s
 * MMH, 4.544 kg/s N2O4, chamber pressure 17.5 bar as in the engine-on burn), for the manual's
 * verification runs (§11.12.2). Shared by engine.test.ts and the plot script.
 */
import { FluidPort } from '../../../worker/kernel/ports.js';
import { Engine } from '../../../worker/models/rocketpropulsion/engine.js';
import { correctedContext } from '../reference/context.js';
import type { SimLog } from '../../../worker/kernel/log.js';

export const NOMINAL_FUEL = 2.995;
export const NOMINAL_OX = 4.544;
/** Chamber pressure of the engine-on burn's first steps [Pa] (the mean of the two inlet pressures). */
export const NOMINAL_PC = 17.4961e5;

export function engineAt(fuel: number, ox: number, altitude: number, pc = NOMINAL_PC, log?: SimLog) {
  const engine = Object.assign(new Engine('20_Engine', correctedContext(log)), {
    inputPortFuel: new FluidPort('fuel', 'PureLiquidPort'),
    inputPortOxidizer: new FluidPort('ox', 'PureLiquidPort'),
  });
  engine.init();
  engine.alt = altitude;
  engine.inputPortFuel.setOutput('Fuel', pc, 290, fuel);
  engine.inputPortOxidizer.setOutput('Oxidizer', pc, 290, ox);
  engine.timeStep(0, 2);
  return { thrust: engine.thrust, isp: engine.ISP, cf: engine.cf, cstar: engine.cstar, of: engine.OF, pe: engine.pe, k: engine.k };
}

/** Throttling from 100 % to 10 %: both flows (constant O/F) or the fuel alone (manual Figs. 10, 11). */
export function throttling(fuelOnly: boolean, log?: SimLog) {
  return Array.from({ length: 10 }, (_, i) => {
    const s = 1 - 0.1 * i;
    return { level: s, ...engineAt(NOMINAL_FUEL * s, fuelOnly ? NOMINAL_OX : NOMINAL_OX * s, 600e3, NOMINAL_PC, log) };
  });
}

/** The last figure of a CEA output line such as ` C*, m/s   1739.99 ...` (the ε = 100 exit column). */
function ceaValue(text: string, label: string): number {
  const line = text.split('\n').find((l) => l.trimStart().startsWith(label));
  if (!line) throw new Error(`no "${label}" line in the CEA output`);
  return Number(line.trim().split(/\s+/).pop());
}

/**
 * The model's ideal c* and ideal vacuum Isp (efficiencies η_c* and η_cf taken out) against NASA
 * CEA's shifting-equilibrium figures at the same chamber pressure, O/F and ε = 100.
 */
export function ceaGap(ceaText: string) {
  const e = engineAt(NOMINAL_FUEL, NOMINAL_OX, 1000e3);
  const eta = 0.94 * 0.99;
  const cstar = ceaValue(ceaText, 'C*, m/s');
  const ivac = ceaValue(ceaText, 'Ivac, m/s') / 9.80665;
  const modelIvac = e.isp / eta;
  return { of: e.of, cstarModel: e.cstar, cstarCea: cstar, cstarGap: e.cstar / cstar - 1, ivacModel: modelIvac, ivacCea: ivac, ivacGap: modelIvac / ivac - 1, deliveredIsp: e.isp };
}
