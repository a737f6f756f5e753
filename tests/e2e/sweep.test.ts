/**
 * The Sweep panel in real headless Chromium: a 16-case sweep on the page's Web Workers, its
 * envelope plot's pixels, the summary table's rows, the CSV download (equal to `osk-sim sweep`
 * of the same spec), and that the page keeps drawing while the sweep runs.
 * UPDATE_SCREENSHOT=1 writes docs/sweep-envelope.png (the README's picture).
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import * as ui from '../helpers/app-harness.js';
import { appForFile, ROOT, type App } from '../helpers/app-harness.js';
import { runCli, tempDir } from '../helpers/cli.js';

let app: App;
let page: Page;

appForFile((a) => {
  app = a;
  page = a.page;
});

// osk-3.7: its numbers are the same to the last bit in Chromium and in Node.
const SPEC = (input: string) => `input: ${input}
physics: osk-3.7
duration: 600
gravityClock: 56114.54898148148
seed: 4
combine: latin-hypercube
samples: 16
parameters:
  - name: [00_HPBottle.ptotal, 01_HPBottle.ptotal]
    label: bottle_bar
    distribution: { type: normal, mean: 280, sd: 10 }
  - name: 12_PReg.pcoeff[0]
    label: fuel_regulator_bar
    distribution: { type: uniform, low: 18, high: 20.5 }
metrics:
  - { name: fuel_tank_max_bar, column: 17_Tank.PFuT, stat: max }
  - { name: thrust_mean, column: 20_Engine.thrust, stat: mean }
  - { name: t_bottle_below_150bar, when: "00_HPBottle.ptotal < 15000000" }
envelope: [17_Tank.PFuT, 20_Engine.thrust]
`;

const byId = (id: string) => page.getByTestId(id);

describe('Sweep panel', () => {
  it('runs a 16-case sweep on Web Workers: the page keeps drawing, envelope pixels, table rows, the same table on 3 workers, CSV equal to the CLI', async () => {
    await page.goto(app.url);
    await expect.poll(() => byId('log').textContent(), { timeout: 20_000 }).toContain('Loaded Rocket-Stage-Simulation.xml');
    await ui.menu(page, 'menu-figures', 'menu-figures-sweep');
    await byId('sweep-panel').waitFor();
    await byId('sweep-spec').fill(SPEC('Rocket-Stage-Simulation.xml'));
    // One worker per core; the frame governor holds some back while the page misses frames.
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    expect(await byId('sweep-workers').inputValue()).toBe(String(cores));

    // Count animation frames while the sweep runs.
    await page.evaluate(() => {
      const w = window as unknown as { frames_: number; counting: boolean };
      w.frames_ = 0;
      w.counting = true;
      const tick = () => {
        if (!w.counting) return;
        w.frames_++;
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    const t0 = Date.now();
    await byId('sweep-run').click();
    await expect.poll(() => byId('sweep-status').textContent(), { timeout: 20_000, interval: 50 }).toMatch(new RegExp(`cases · [\\d.]+ s · (running on [1-${cores}] of ${cores} workers|done)$`));
    await expect.poll(() => byId('sweep-status').getAttribute('data-state'), { timeout: 120_000, interval: 50 }).toBe('done');
    const seconds = (Date.now() - t0) / 1000;
    const frames = await page.evaluate(() => {
      const w = window as unknown as { frames_: number; counting: boolean };
      w.counting = false;
      return w.frames_;
    });
    expect(await byId('sweep-status').textContent()).toMatch(/^16\/16 cases · [\d.]+ s · done$/);
    // The page keeps drawing (the ≥ 30 fps target is measured by npm run bench: bench-sweep-ui).
    expect(frames / seconds, `${frames} frames in ${seconds} s`).toBeGreaterThanOrEqual(10);

    // The table: the CLI's header and one row per case, in case order, all ok.
    const header = await page.locator('[data-testid="sweep-table"] thead th').allTextContents();
    expect(header).toEqual(['case', 'seed', 'bottle_bar', 'fuel_regulator_bar', 'fuel_tank_max_bar', 'thrust_mean', 't_bottle_below_150bar', 'status', 'reason']);
    const rows = page.locator('[data-testid="sweep-table"] tbody tr');
    expect(await rows.count()).toBe(16);
    const first = await page.locator('[data-testid="sweep-table"] tbody tr td:first-child').allTextContents();
    expect(first).toEqual([...Array(16).keys()].map(String));
    expect(await page.locator('[data-testid="sweep-table"] tbody td:nth-child(8)').allTextContents()).toEqual(Array(16).fill('ok'));

    const shot = await byId('sweep-panel').screenshot();
    if (process.env['UPDATE_SCREENSHOT']) {
      mkdirSync(join(ROOT, 'docs'), { recursive: true });
      writeFileSync(join(ROOT, 'docs', 'sweep-envelope.png'), shot);
    } else writeFileSync(join(app.dir, 'sweep-envelope.png'), shot);

    // The envelope: both bands and the nominal line are drawn.
    const sel = '[data-testid="sweep-envelope"]';
    const minMax = await ui.countColour(page, sel, [0xc6, 0xdb, 0xef], 6);
    const band = await ui.countColour(page, sel, [0x6b, 0xae, 0xd6], 6);
    const nominal = await ui.countColour(page, sel, [0xd6, 0x27, 0x28], 20);
    expect(minMax, 'min–max band pixels').toBeGreaterThan(500);
    expect(band, '5–95 % band pixels').toBeGreaterThan(500);
    expect(nominal, 'nominal line pixels').toBeGreaterThan(300);
    // The scatter has its points.
    expect(await ui.countColour(page, '[data-testid="sweep-scatter"]', [0x1f, 0x77, 0xb4], 10)).toBeGreaterThan(100);

    // The CSV download is the summary `osk-sim sweep` writes for the same spec.
    const downloaded = page.waitForEvent('download');
    await byId('sweep-download').click();
    const csv = readFileSync((await (await downloaded).path())!, 'utf8');
    const dir = tempDir();
    writeFileSync(join(dir, 'spec.yaml'), SPEC(join(ROOT, 'work', 'Rocket-Stage-Simulation.xml')));
    // Two workers (or more) give the same table.
    const table = async () => (await page.locator('[data-testid="sweep-table"] tbody').textContent()) ?? '';
    const before = await table();
    await byId('sweep-workers').fill('3');
    await byId('sweep-run').click();
    await expect.poll(() => byId('sweep-status').getAttribute('data-state'), { timeout: 120_000, interval: 50 }).toBe('done');
    expect(await table()).toBe(before);

    const cli = runCli(['sweep', join(dir, 'spec.yaml'), '--out', join(dir, 'out'), '--workers', '1', '--quiet']);
    expect(cli.status).toBe(0);
    expect(csv).toBe(readFileSync(join(dir, 'out', 'summary.csv'), 'utf8'));
    expect(app.pageErrors).toEqual([]);
  });

  it('the form writes a grid spec over one parameter, and it runs', async () => {
    await page.locator('.sweep-form summary').click();
    await byId('sweep-form-steps').fill('20');
    await byId('sweep-form-p1-num').fill('3');
    await byId('sweep-form-apply').click();
    const text = await byId('sweep-spec').inputValue();
    expect(text).toContain('  - name: 12_PReg.pcoeff[0]\n    linspace: { from: 18, to: 20, num: 3 }');
    await byId('sweep-run').click();
    await expect.poll(() => byId('sweep-status').getAttribute('data-state'), { timeout: 60_000, interval: 50 }).toBe('done');
    expect(await page.locator('[data-testid="sweep-table"] tbody tr').count()).toBe(3);
    expect(await page.locator('[data-testid="sweep-table"] thead th').allTextContents()).toEqual(['case', 'seed', '12_PReg.pcoeff[0]', 'final', 'max', 'min', 'status', 'reason']);
  });

  it('a bad spec shows its errors with line and key, and nothing runs', async () => {
    await byId('sweep-spec').fill(SPEC('Rocket-Stage-Simulation.xml').replace('12_PReg.pcoeff[0]', '12_PReg.pcoef[0]'));
    await byId('sweep-run').click();
    await expect.poll(() => byId('sweep-error').textContent(), { timeout: 20_000 }).toContain('spec:12: parameters[1].name: 12_PReg has no variable "pcoef"');
    expect(await byId('sweep-status').getAttribute('data-state')).toBe('error');
    expect(await byId('sweep-run').isEnabled()).toBe(true);
  });
});
