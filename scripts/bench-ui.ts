/**
 * UI benchmark (not a test): frame rate of the page with four live plots while the simulation
 * runs at full speed in the Web Worker, and how long commands take to be answered meanwhile.
 */
import { command, commandLatency, createPlot, measureFps, menu, startApp } from '../tests/helpers/app-harness.js';

const app = await startApp();
try {
  const { page } = app;
  await page.goto(app.url);
  await page.getByTestId('log').filter({ hasText: 'Loaded Rocket-Stage-Simulation.xml' }).waitFor({ timeout: 30_000 });
  await menu(page, 'menu-file', 'menu-file-run');
  await createPlot(page, ['20_ENGINE-THRUST', '22_STRUCTURE-SCPOSALT']);
  await createPlot(page, ['17_TANK-PFUT', '17_TANK-POXT']);
  await createPlot(page, ['22_STRUCTURE-SCVELOCITYX', '22_STRUCTURE-SCVELOCITYY', '22_STRUCTURE-SCVELOCITYZ']);
  await createPlot(page, ['22_STRUCTURE-SCPOSLAT', '22_STRUCTURE-SCPOSLON']);
  await page.getByTestId('speed').selectOption('fast');
  await page.waitForTimeout(2000);
  const fps = await measureFps(page, 5000);
  const latencies: number[] = [];
  for (let i = 0; i < 10; i++) latencies.push(await commandLatency(page, 'get 22_Structure scPosAlt'));
  const steps = await page.getByTestId('run-state-step').textContent();
  const rtf = await page.getByTestId('run-state-rtf').textContent();
  await command(page, 'stop');
  latencies.sort((a, b) => a - b);
  console.log(`ui, four live plots at full speed: ${fps.toFixed(1)} frames/s; command reply median ${latencies[5]!.toFixed(1)} ms, max ${latencies[9]!.toFixed(1)} ms (at step ${steps}, real-time factor ${rtf})`);
} finally {
  await app.close();
}
