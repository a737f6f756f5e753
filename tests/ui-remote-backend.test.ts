// The remote backend learns the readable variables for the Plot dialog from help replies.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { instancesFromHelp } from '../src/app/remote-backend.js';
import { CommandEngine } from '../worker/control/commands.js';
import { SimRunner } from '../worker/control/runner.js';
import { loadSimulation } from '../worker/kernel/simulation.js';
import { NUMERIC_TYPES } from '../worker/kernel/telemetry-layout.js';

describe('instancesFromHelp', () => {
  it('lists every instance with its numeric scalar variables, as the worker does', () => {
    const sim = loadSimulation(readFileSync(new URL('../work/Rocket-Stage-Simulation.xml', import.meta.url), 'utf8'), 'x.xml');
    const engine = new CommandEngine(sim, new SimRunner(sim));
    const help = (topic: string) => engine.execute(`help ${topic}`).text;
    const parsed = instancesFromHelp(help('components'), help('manipulatables'), help('readables'));
    const expected = sim.instances.names().map((name) => {
      const inst = sim.instances.get(name)!;
      const numeric = Object.keys(inst.variables).filter((v) => NUMERIC_TYPES.has(inst.variables[v]!.type));
      return { name, className: inst.className, variables: numeric.sort((a, b) => a.localeCompare(b)).map((v) => ({ name: v })) };
    });
    expect(parsed).toEqual(expected);
    const structure = parsed.find((i) => i.name === '22_Structure')!;
    expect(structure.variables.map((v) => v.name)).toContain('wQuat');
    expect(parsed.find((i) => i.name === '02_Pipe')!.variables.map((v) => v.name)).not.toContain('temperatures');
    expect(parsed.find((i) => i.name === '00_HPBottle.outputPort')!.variables.map((v) => v.name)).toContain('pressure');
  });
});
