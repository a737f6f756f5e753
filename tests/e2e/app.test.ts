/**
 * End-to-end tests of the browser MMI in real headless Chromium (Debian's /usr/bin/chromium,
 * driven by playwright-core). The app is built with vite into a temporary folder and served on
 * a free loopback port. The tests look at text and at pixels: a plot must have series-coloured
 * pixels, the ground track track-coloured ones, the 3D canvas a rendered Earth.
 *
 * UPDATE_SCREENSHOT=1 writes the mid-run screenshot to docs/screenshot.png (for the README);
 * otherwise it goes to the temporary folder.
 */
import { spawn, spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { describe, expect, it } from 'vitest';
import * as ui from '../helpers/app-harness.js';
import { appForFile, ROOT, type App } from '../helpers/app-harness.js';

const DEFAULT_INPUT = join(ROOT, 'work/Rocket-Stage-Simulation.xml');

let app: App;
let page: Page;
let url: string;
let dir: string;

appForFile((a) => {
  app = a;
  ({ page, url, dir } = a);
});

const byId = (id: string) => page.getByTestId(id);
/** Waits for the page to catch up; generous, because CI runs other test files alongside. */
const poll = <T>(fn: () => T | Promise<T>) => expect.poll(fn, { timeout: 20_000, interval: 50 });
const menu = (menuId: string, itemId: string) => ui.menu(page, menuId, itemId);
const command = (line: string) => ui.command(page, line);
const createPlot = (headers: readonly string[]) => ui.createPlot(page, headers);
const countColour = (sel: string, rgb: readonly [number, number, number], tol?: number) => ui.countColour(page, sel, rgb, tol);
const canvasVariety = (sel: string, bg: readonly [number, number, number]) => ui.canvasVariety(page, sel, bg);
const canvasHash = (sel: string) => ui.canvasHash(page, sel);
const steps = async () => Number(await byId('run-state-step').textContent());

describe('browser MMI', () => {
  it('opens with the bundled default input loaded', async () => {
    await page.goto(url);
    await poll(() => byId('log').textContent()).toContain('Loaded Rocket-Stage-Simulation.xml');
    expect(await byId('source').textContent()).toContain('Rocket-Stage-Simulation.xml');
    expect(await byId('run-state-state').textContent()).toBe('NOT_RUNNING');
    // The bundled examples are listed in the File menu.
    await byId('menu-file').click();
    expect(await byId('menu-example-Rocket-Stage-Simulation.xml').isVisible()).toBe(true);
    await page.keyboard.press('Escape');
  });

  it('runs from the File menu and shows the command reply and the run state', async () => {
    await menu('menu-file', 'menu-file-run');
    await poll(() => byId('cmd-output').textContent()).toContain('[RUN] Command successful: "run".');
    await poll(() => byId('run-state-state').textContent()).toBe('RUNNING');
    await poll(steps).toBeGreaterThan(2);
    expect(await byId('run-state-time').textContent()).toMatch(/^2010-03-01T22:5\d:\d\d\.\d{3} UTC$/);
    // The Log Window shows the latest logged values with units.
    await poll(() => byId('log-values').textContent()).toContain('20_ENGINE-THRUST');
  });

  it('answers a typed command, recalls it with Up', async () => {
    const reply = await command('get 20_Engine thrust');
    expect(reply).toMatch(/^\[GET\] Command successful \("get"\): 20_Engine\.thrust == "[-\d.E]+"\.$/);
    await byId('cmd-input').press('ArrowUp');
    expect(await byId('cmd-input').inputValue()).toBe('get 20_Engine thrust');
    await byId('cmd-input').fill('');
    expect(await command('frobnicate')).toBe('[CMDHandler] Unknown command: "frobnicate"');
  });

  it('draws a plot, the ground track and the 3D view', async () => {
    // Fast to step 1500 (50 min of flight, the stage still near the Earth), held there.
    await byId('stop-at').fill('1500');
    await byId('stop-at').press('Enter');
    await byId('speed').selectOption('fast');
    const plot = await createPlot(['20_ENGINE-THRUST', '22_STRUCTURE-SCPOSALT']);
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    // The header shows the panels' frame sample, which follows the state within a few frames.
    await poll(steps).toBe(1500);
    const canvas = `[data-testid="${plot}"] canvas`;
    // Series 1 is drawn in #4fc3f7, series 2 in #ffb74d.
    await poll(() => countColour(canvas, [0x4f, 0xc3, 0xf7])).toBeGreaterThan(100);
    await poll(() => countColour(canvas, [0xff, 0xb7, 0x4d])).toBeGreaterThan(100);
    expect(await byId(plot).locator('.u-legend').textContent()).toContain('20_ENGINE-THRUST [N]');
    // Ground track: the track (#ff5252) and a position read-out.
    await poll(() => countColour('[data-testid="ground-track-canvas"]', [0xff, 0x52, 0x52], 30)).toBeGreaterThan(100);
    expect(await byId('ground-track-position').textContent()).toMatch(/^lat -?\d+\.\d{3}°  lon -?\d+\.\d{3}°/);
    // 3D: an Earth with land, ocean and coasts filling much of the view, not a blank canvas.
    await poll(() => byId('view3d-time').textContent()).toMatch(/^2010-03-01T23:45:00\.000 UTC {3}step 1500/);
    await byId('view3d-earth').click();
    await page.waitForTimeout(300);
    const v = await canvasVariety('[data-testid="view3d-canvas"]', [5, 8, 11]);
    const area = await page.locator('[data-testid="view3d-canvas"]').evaluate((c: HTMLCanvasElement) => c.width * c.height);
    expect(v.filled).toBeGreaterThan(area * 0.04);
    expect(v.colours).toBeGreaterThan(50);
  });

  it('holds, stops and resumes', async () => {
    // Held at step 1500 by the hold field: no steps while held.
    await page.waitForTimeout(400);
    expect(await steps()).toBe(1500);
    await byId('speed').selectOption('realtime');
    await menu('menu-file', 'menu-file-resume');
    await poll(() => byId('run-state-state').textContent()).toBe('RUNNING');
    expect(await byId('cmd-output').textContent()).toContain('[RESUME] Command successful: "resume".');
    await poll(steps).toBeGreaterThan(1500);
    await menu('menu-file', 'menu-file-stop');
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    expect(await byId('cmd-output').textContent()).toContain('[STOP] Command successful: "stop".');
    await page.waitForTimeout(500);
    const held = await steps();
    await page.waitForTimeout(600);
    expect(await steps()).toBe(held);
    await menu('menu-file', 'menu-file-resume');
    await poll(() => byId('run-state-state').textContent()).toBe('RUNNING');
    await poll(steps).toBeGreaterThan(held);
  });

  it('keeps four live plots drawing at full speed and answers commands meanwhile', async () => {
    // Frame rate and reply latency are measured by `npm run bench` (scripts/bench-ui.ts).
    await createPlot(['17_TANK-PFUT', '17_TANK-POXT']);
    const p3 = await createPlot(['22_STRUCTURE-SCVELOCITYX', '22_STRUCTURE-SCVELOCITYY', '22_STRUCTURE-SCVELOCITYZ']);
    const p4 = await createPlot(['22_STRUCTURE-SCPOSLAT', '22_STRUCTURE-SCPOSLON']);
    await byId('speed').selectOption('fast');
    await poll(async () => Number((await byId('run-state-rtf').textContent())?.replace('×', ''))).toBeGreaterThan(100);
    const plots = await page.locator('[data-testid^="plot-"][data-testid$="-png"]').count();
    expect(plots).toBe(4);
    for (const plot of [p3, p4]) {
      const canvas = `[data-testid="${plot}"] canvas`;
      const before = await canvasHash(canvas);
      await poll(() => canvasHash(canvas)).not.toBe(before);
    }
    const at = await steps();
    expect(await command('get 22_Structure scPosAlt')).toMatch(/^\[GET\] Command successful \("get"\): 22_Structure\.scPosAlt == "[\d.E]+"\.$/);
    await poll(steps).toBeGreaterThan(at);
    expect(await byId('run-state-state').textContent()).toBe('RUNNING');
  });

  it('takes a mid-run screenshot', async () => {
    await page.waitForTimeout(1000);
    expect(await byId('run-state-state').textContent()).toBe('RUNNING');
    const target = process.env['UPDATE_SCREENSHOT'] ? join(ROOT, 'docs/screenshot.png') : join(dir, 'screenshot.png');
    mkdirSync(join(target, '..'), { recursive: true });
    await page.screenshot({ path: target });
    expect(readFileSync(target).length).toBeGreaterThan(50_000);
    // The next tests need no full speed; on a loaded CI machine it slows every click.
    await byId('speed').selectOption('realtime');
  });

  it('shows the reader error of a broken file and keeps the previous simulation', async () => {
    const broken = join(ROOT, 'tests/fixtures/bad/truncated.xml');
    await menu('menu-file', 'menu-file-open');
    // The menu item opens the hidden file input; hand it the file.
    await byId('file-input').setInputFiles(broken);
    await poll(() => byId('load-error').isVisible()).toBe(true);
    expect(await byId('load-error-message').textContent()).toMatch(/^truncated\.xml:\d+: \S/);
    expect(await byId('run-state-state').textContent()).toBe('RUNNING');
    expect(await command('get 20_Engine thrust')).toMatch(/^\[GET\] Command successful/);
    await byId('load-error-close').click();
    expect(await byId('load-error').isVisible()).toBe(false);
  });

  it('downloads a result table identical to osk-sim --steps N (wall-clock lines aside)', async () => {
    const N = 25;
    await menu('menu-file', 'menu-example-Rocket-Stage-Simulation.xml');
    await poll(() => byId('run-state-state').textContent()).toBe('NOT_RUNNING');
    await byId('stop-at').fill(String(N));
    await byId('stop-at').press('Enter');
    await menu('menu-file', 'menu-file-run');
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    await poll(steps).toBe(N);
    await menu('menu-file', 'menu-file-shutdown');
    await poll(() => byId('run-state-state').textContent()).toBe('FINISHED');
    const downloading = page.waitForEvent('download');
    await menu('menu-results', 'menu-results-table');
    const file = await downloading;
    expect(file.suggestedFilename()).toBe('Rocket-Stage-Simulation-result.txt');
    const browserTable = readFileSync((await file.path())!, 'utf8');

    const cliOut = join(dir, 'cli.txt');
    const r = spawnSync(process.execPath, [join(ROOT, 'bin/osk-sim.mjs'), DEFAULT_INPUT, cliOut, '--steps', String(N), '--quiet'], { encoding: 'utf8' });
    expect(r.status, r.stderr).toBe(0);
    const cliTable = readFileSync(cliOut, 'utf8');
    const wallClock = /^(Start time|End time|Simulation duration): .*$/gm;
    expect(browserTable.replace(wallClock, '$1: …')).toBe(cliTable.replace(wallClock, '$1: …'));
    expect(browserTable.split('\n').length).toBeGreaterThan(10);
  });

  it('opens a result table and plots it with no simulation', async () => {
    await menu('menu-figures', 'menu-figures-open-table');
    await byId('file-input').setInputFiles(join(ROOT, 'tests/fixtures/engine-on/output.txt'));
    await poll(() => byId('source').textContent()).toContain('result table output.txt');
    const plot = await createPlot(['20_ENGINE-THRUST']);
    const canvas = `[data-testid="${plot}"] canvas`;
    await poll(() => countColour(canvas, [0x4f, 0xc3, 0xf7])).toBeGreaterThan(100);
    await poll(() => countColour('[data-testid="ground-track-canvas"]', [0xff, 0x52, 0x52], 30)).toBeGreaterThan(20);

    // Drag-zoom changes the drawing; a double click brings back the whole run, pixel for pixel.
    const whole = await canvasHash(canvas);
    const box = (await page.locator(`[data-testid="${plot}"] .u-over`).boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    await poll(() => canvasHash(canvas)).not.toBe(whole);
    await page.mouse.dblclick(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.move(box.x - 40, box.y - 40);
    await poll(() => canvasHash(canvas)).toBe(whole);

    // Exports: the plotted column at full resolution as CSV, the drawing as PNG.
    const csvDownload = page.waitForEvent('download');
    await byId(`${plot}-csv`).click();
    const csv = readFileSync((await (await csvDownload).path())!, 'utf8').trim().split('\n');
    expect(csv[0]).toBe('Mission Time,20_ENGINE-THRUST [N]');
    expect(csv).toHaveLength(301);
    expect(csv[1]).toBe('2010-03-01T22:55:02.000,23000.78268');
    const pngDownload = page.waitForEvent('download');
    await byId(`${plot}-png`).click();
    const png = readFileSync((await (await pngDownload).path())!);
    expect(png.subarray(1, 4).toString()).toBe('PNG');
    expect(png.length).toBeGreaterThan(5000);
    // Back to the simulation: the table's plots close, the live source is shown again.
    await menu('menu-figures', 'menu-figures-live');
    expect(await byId('source').textContent()).toContain('Rocket-Stage-Simulation.xml');
    expect(await byId(plot).count()).toBe(0);
  });

  it('drives a remote osk-sim --serve through Simulator → Connect', async () => {
    const origin = url.replace(/\/$/, '');
    const proc = spawn(process.execPath, [join(ROOT, 'bin/osk-sim.mjs'), DEFAULT_INPUT, join(dir, 'served.txt'), '--serve', '--port', '0', '--fast', '--allow-origin', origin]);
    const exited = new Promise<number | null>((r) => proc.on('exit', r));
    try {
      const wsUrl = await new Promise<string>((resolve, reject) => {
        let err = '';
        proc.stderr.on('data', (d: Buffer) => {
          err += String(d);
          const m = /serving on (ws:\/\/\S+)/.exec(err);
          if (m) resolve(m[1]!);
        });
        proc.on('exit', (code) => reject(new Error(`osk-sim --serve exited ${code}: ${err}`)));
      });
      await menu('menu-simulator', 'menu-simulator-connect');
      await byId('connect-url').fill(wsUrl);
      await byId('connect-ok').click();
      await poll(() => byId('log').textContent()).toContain(`Connected to ${wsUrl}`);
      await poll(() => byId('log').textContent()).toContain(`Loaded ${wsUrl}`);
      expect(await byId('source').textContent()).toBe(`${wsUrl} · physics corrected · remote osk-sim --serve`);
      // What the wire cannot do is off, and says why.
      expect(await byId('speed').isDisabled()).toBe(true);
      expect(await byId('speed').locator('xpath=..').getAttribute('title')).toContain("osk-sim's --fast flag");
      expect(await byId('stop-at').isDisabled()).toBe(true);
      expect(await byId('menu-results-table').getAttribute('title')).toContain('its own output file');
      // Plot dialog → a variable the input does not log: subscribed on the server, plotted here.
      await menu('menu-figures', 'menu-figures-plot');
      // Remote variables get their units from the layout (the help texts carry none).
      await byId('plot-dialog-instance').selectOption('00_HPBottle');
      expect(await byId('plot-dialog-variable').textContent()).toContain('ptotal [Pa]');
      await byId('plot-dialog-instance').selectOption('00_HPBottle.outputPort');
      await byId('plot-dialog-variable').selectOption('temperature');
      await byId('plot-dialog-add').click();
      const header = '00_HPBOTTLE.OUTPUTPORT-TEMPERATURE';
      await poll(() => byId(`plot-dialog-column-${header}`).isChecked()).toBe(true);
      const plots = page.locator('[data-testid^="plot-"][data-testid$="-png"]');
      const before = await plots.count();
      await byId('plot-dialog-create').click();
      await poll(() => plots.count()).toBe(before + 1);
      const plot = (await plots.nth(before).getAttribute('data-testid'))!.replace(/-png$/, '');
      expect(await byId(plot).locator('.u-legend').textContent()).toContain(`${header} [K]`);
      expect(await command('run')).toBe('[RUN] Command successful: "run".');
      await poll(() => byId('run-state-state').textContent()).toBe('RUNNING');
      await poll(steps).toBeGreaterThan(100);
      await poll(() => countColour('[data-testid="ground-track-canvas"]', [0xff, 0x52, 0x52], 30)).toBeGreaterThan(100);
      await poll(() => countColour(`[data-testid="${plot}"] canvas`, [0x4f, 0xc3, 0xf7])).toBeGreaterThan(100);
      await poll(() => byId('log-values').textContent()).toContain(header);
      // The page follows the --fast run (asking for 60 rows a second) instead of being dropped.
      const at = await steps();
      await page.waitForTimeout(1500);
      expect(await steps()).toBeGreaterThan(at + 100);
      expect(await byId('log').textContent()).not.toContain(`Connection to ${wsUrl} closed`);
      expect(await command('stop')).toBe('[STOP] Command successful: "stop".');
      await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
      expect(await command('shutdown')).toMatch(/^\[SHUTDOWN\] Command successful/);
      expect(await exited).toBe(0);
      expect(readFileSync(join(dir, 'served.txt'), 'utf8')).toMatch(/\nEnd time: /);
    } finally {
      proc.kill();
    }
    await menu('menu-simulator', 'menu-simulator-local');
    await poll(() => byId('source').textContent()).toBe('Rocket-Stage-Simulation.xml · physics corrected · in-page worker');
  });

  it('is usable from the keyboard: menus, dialog, command line', async () => {
    await byId('menu-figures').focus();
    await page.keyboard.press('ArrowDown');
    const focused = () => page.evaluate(() => document.activeElement?.getAttribute('data-testid'));
    expect(await focused()).toBe('menu-figures-open-table');
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('ArrowDown');
    expect(await focused()).toBe('menu-figures-plot');
    await page.keyboard.press('Enter');
    await poll(() => byId('plot-dialog').isVisible()).toBe(true);
    expect(await focused()).toMatch(/^plot-dialog-column-/);
    await page.keyboard.press('Escape');
    await poll(() => byId('plot-dialog').isVisible()).toBe(false);
    await byId('cmd-input').focus();
    await page.keyboard.type('help');
    await page.keyboard.press('Enter');
    await poll(() => byId('cmd-output').textContent()).toContain('[HELP]');
  });

  it('logged no page errors', () => {
    expect(app.pageErrors).toEqual([]);
  });
});

/** The issue-9 defects, each checked by text or pixels in the page. */
describe('browser MMI at full speed: first use, hold, console, layout, plots, files, sources', () => {
  const loaded = async (query = '') => {
    await page.goto(url + query);
    await poll(() => byId('tool-run').isEnabled()).toBe(true);
  };
  /** A page with nothing kept from earlier tests (history, layout, plots). */
  const fresh = async (query = '') => {
    await page.goto(url);
    await page.evaluate(() => localStorage.clear());
    await loaded(query);
  };
  const attr = (id: string, name: string) => byId(id).getAttribute(name);
  const note = () => byId('stop-at-note').textContent();

  it('first use: toolbar Run/Stop/Resume/Step, a hint, "waiting for data"; the hold field shows the hold in force (1, 10)', async () => {
    await fresh();
    expect(await byId('cmd-hint').textContent()).toContain('get 20_Engine thrust');
    expect(await byId('ground-track-position').textContent()).toBe('Waiting for data…');
    expect(await byId('view3d-time').textContent()).toBe('Waiting for data…');
    expect(await byId('tool-stop').isDisabled()).toBe(true);
    await byId('tool-step').click();
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    await poll(note).toBe('Held at step 1.');
    await poll(() => byId('run-state-step').textContent()).toBe('1');
    await byId('tool-step').click();
    await poll(() => byId('run-state-step').textContent()).toBe('2');
    // Below the current step: refused, with a message; the field shows no hold.
    await byId('stop-at').fill('1');
    await byId('stop-at').press('Enter');
    await poll(note).toBe('Hold at step 1 not set: the run is already at step 2.');
    expect(await byId('stop-at').inputValue()).toBe('');
    // Set, then cleared: no hold remains.
    await byId('stop-at').fill('40');
    await byId('stop-at').press('Enter');
    await poll(note).toBe('holds after step 40');
    await byId('stop-at').fill('');
    await byId('stop-at').press('Enter');
    await poll(note).toBe('');
    await byId('stop-at').fill('6');
    await byId('stop-at').press('Enter');
    await poll(note).toBe('holds after step 6');
    await byId('tool-resume').click();
    await poll(note).toBe('Held at step 6.');
    await poll(() => byId('run-state-step').textContent()).toBe('6');
    expect(await byId('stop-at').inputValue()).toBe('');
    // The same value again, after it was reached: said, not ignored.
    await byId('stop-at').fill('6');
    await byId('stop-at').press('Enter');
    await poll(note).toBe('Hold at step 6 not set: the run is already at step 6.');
    // Reloading the example drops the hold, and the field says so.
    await byId('stop-at').fill('500');
    await byId('stop-at').press('Enter');
    await poll(note).toBe('holds after step 500');
    await menu('menu-file', 'menu-example-Rocket-Stage-Simulation.xml');
    await poll(() => byId('run-state-state').textContent()).toBe('NOT_RUNNING');
    await poll(note).toBe('');
    expect(await byId('stop-at').inputValue()).toBe('');
  });

  it('console: history keeps the half-typed line and survives a reload, Tab completes, plain replies, focus back after a menu command (13)', async () => {
    const input = byId('cmd-input');
    await command('get 20_Engine thrust');
    await input.fill('hel');
    await input.press('ArrowUp');
    expect(await input.inputValue()).toBe('get 20_Engine thrust');
    await input.press('ArrowDown');
    expect(await input.inputValue()).toBe('hel');
    // "ge" could be get or geta: the common part, and both listed.
    await input.fill('ge');
    await input.press('Tab');
    expect(await input.inputValue()).toBe('get');
    expect(await byId('cmd-completions').last().textContent()).toBe('get  geta');
    await input.pressSequentially(' 20_E');
    await input.press('Tab');
    expect(await input.inputValue()).toBe('get 20_Engine');
    expect(await byId('cmd-completions').last().textContent()).toContain('20_Engine');
    await input.pressSequentially(' thr');
    await input.press('Tab');
    expect(await input.inputValue()).toBe('get 20_Engine thrust ');
    await input.fill('');
    expect(await command('set 00_HPBottle mass abc')).toBe('[SET] Error: not a number: "abc"');
    expect(await command('help 99_Nothing')).toContain('The instance "99_Nothing" is unknown');
    await menu('menu-file', 'menu-file-stop');
    await poll(() => page.evaluate(() => document.activeElement?.getAttribute('data-testid'))).toBe('cmd-input');
    await loaded();
    await byId('cmd-input').press('ArrowUp');
    expect(await byId('cmd-input').inputValue()).toBe('help 99_Nothing');
  });

  it('layout: panels resize, move, maximise; nothing cut at 1280×720; panels stack at phone width (9)', async () => {
    const box = async (id: string) => (await byId(id).boundingBox())!;
    const before = await box('ground-track');
    const grip = await box('ground-track-resize');
    await page.mouse.move(grip.x + grip.width / 2, grip.y + grip.height / 2);
    await page.mouse.down();
    await page.mouse.move(grip.x + 200, grip.y + 150, { steps: 4 });
    await page.mouse.up();
    await poll(async () => (await box('ground-track')).width).toBeGreaterThan(before.width + 100);
    expect((await box('ground-track')).height).toBeGreaterThan(before.height + 80);
    // Drag the 3D view's title onto the Cmd Window: it goes before it.
    const title = await box('view3d-title');
    const cmd = await box('cmd-window');
    await page.mouse.move(title.x + 20, title.y + title.height / 2);
    await page.mouse.down();
    await page.mouse.move(cmd.x + 20, cmd.y + cmd.height / 2, { steps: 6 });
    await page.mouse.up();
    const order = () => page.evaluate(() => [...document.querySelectorAll('[data-testid="workspace"] > .panel')].map((p) => p.getAttribute('data-testid')));
    await poll(async () => (await order()).indexOf('view3d')).toBeLessThan((await order()).indexOf('cmd-window'));
    await byId('view3d-maximise').click();
    const ws = await box('workspace');
    expect((await box('view3d')).width).toBeGreaterThan(ws.width - 20);
    await page.keyboard.press('Escape');
    await poll(async () => (await box('view3d')).width).toBeLessThan(ws.width / 2);
    await byId('menu-panels').click();
    await byId('menu-panels-reset').click();
    await poll(async () => (await order())[0]).toBe('cmd-window');

    await page.setViewportSize({ width: 1280, height: 720 });
    await poll(() => page.evaluate(() => document.querySelector('.topbar')!.getBoundingClientRect().height)).toBeLessThan(40);
    const overflow = await page.evaluate(() => ['.topbar', '.toolbar'].map((s) => { const e = document.querySelector(s)!; return e.scrollWidth - e.clientWidth; }));
    expect(overflow).toEqual([0, 0]);
    // The value column is inside the Log Window, not cut off.
    const cut = await page.evaluate(() => {
      const table = document.querySelector('[data-testid="log-values"]')!.closest('.log-values-box')!.getBoundingClientRect();
      const cell = document.querySelector('[data-testid="log-values"] tbody tr:nth-child(2) td:nth-child(2)')!.getBoundingClientRect();
      return cell.right - table.right;
    });
    expect(cut).toBeLessThanOrEqual(0);
    await page.setViewportSize({ width: 390, height: 844 });
    const widths = await page.evaluate(() => [...document.querySelectorAll('[data-testid="workspace"] > .panel')].map((p) => p.getBoundingClientRect().width));
    expect(Math.min(...widths)).toBeGreaterThan(340);
    await page.setViewportSize({ width: 1600, height: 1000 });
  });

  it('opens a file by its content and says plainly what a wrong one is; tables get units and their own time (5, 6)', async () => {
    const open = async (file: string) => {
      await menu('menu-file', 'menu-file-open');
      await byId('file-input').setInputFiles(file);
    };
    await open(join(ROOT, 'docs/screenshot.png'));
    await poll(() => byId('load-error-message').textContent()).toBe('screenshot.png is binary data, not text. Expected an OSK input file (XML with the root element <OpenSimKitConfigFile>) or an OSK result table (text with a "Result-table:" line and time-stamped rows).');
    expect(await byId('log').textContent()).toContain('screenshot.png is binary data');
    const other = join(dir, 'other.xml');
    writeFileSync(other, '<?xml version="1.0"?>\n<svg width="1"/>\n');
    await open(other);
    await poll(() => byId('load-error-message').textContent()).toContain('other.xml is an XML file whose root element is <svg>, not <OpenSimKitConfigFile>.');
    await open(join(ROOT, 'package.json'));
    await poll(() => byId('load-error-message').textContent()).toContain('package.json is JSON or other structured text.');
    // A result table given as "input" is opened as a table, with units from the descriptors.
    await open(join(ROOT, 'tests/fixtures/engine-on/output.txt'));
    await poll(() => byId('source').textContent()).toContain('result table output.txt');
    await menu('menu-figures', 'menu-figures-plot');
    expect(await byId('plot-dialog-columns').textContent()).toContain('PTOTAL [Pa]');
    await byId('plot-dialog-cancel').click();
    await poll(() => byId('view3d-time').textContent()).toMatch(/^2010-03-01T23:05:00\.000 UTC {3}\|r\| − Rₑ \d+ km$/);
    await menu('menu-figures', 'menu-figures-live');
  });

  it('plots: distinct ticks, MET and UTC over days, coloured y axes, log scale, X–Y, 2× PNG with title and legend (2, 3, 4, 14)', async () => {
    // A 3-day table whose pressure barely changes around 5.6e6 Pa and temperature around 18.8.
    const rows = ['Result-table:', 'Mission Time\t17_TANK-PFUT\t17_TANK-TFUT'];
    const t0 = Date.UTC(2010, 2, 1, 22, 55, 0);
    for (let i = 1; i <= 3 * 24 * 12; i++) rows.push(`${new Date(t0 + i * 300_000).toISOString().slice(0, 23)}\t${(5.6e6 + (i % 7)).toFixed(3)}\t${(18.8 + i * 1e-5).toFixed(6)}`);
    const file = join(dir, 'three-days.txt');
    writeFileSync(file, rows.join('\n') + '\n\n');
    await menu('menu-figures', 'menu-figures-open-table');
    await byId('file-input').setInputFiles(file);
    await poll(() => byId('source').textContent()).toContain('three-days.txt');
    const plot = await createPlot(['17_TANK-PFUT', '17_TANK-TFUT']);
    const ticks = async (axis: string) => ((await attr(plot, axis)) ?? '').split('|');
    const distinct = (a: string[]) => a.length > 1 && new Set(a).size === a.length;
    await poll(async () => distinct(await ticks('data-y-ticks0'))).toBe(true);
    expect(distinct(await ticks('data-y-ticks1'))).toBe(true);
    const met = await ticks('data-x-ticks');
    expect(distinct(met)).toBe(true);
    expect(met.every((l) => /^T\+/.test(l))).toBe(true);
    expect(met.some((l) => /^T\+[12]d/.test(l))).toBe(true);
    await byId(`${plot}-time`).click();
    await poll(async () => (await ticks('data-x-ticks'))[0]).toMatch(/^(\d\d:\d\d\n)?2010-03-0\d$|^\d\d:\d\d/);
    expect(distinct(await ticks('data-x-ticks'))).toBe(true);
    // y axis 1 is drawn in series 1's colour, axis 2 in series 2's: their labels show those colours.
    const canvas = `[data-testid="${plot}"] canvas`;
    const edge = (fromRight: boolean, rgb: [number, number, number]) =>
      page.evaluate(
        ([sel, right, [r, g, b]]) => {
          const c = document.querySelector<HTMLCanvasElement>(sel as string)!;
          const d = c.getContext('2d')!.getImageData(right ? c.width - 60 : 0, 0, 60, c.height).data;
          let n = 0;
          for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i]! - r) < 40 && Math.abs(d[i + 1]! - g) < 40 && Math.abs(d[i + 2]! - b) < 40) n++;
          return n;
        },
        [canvas, fromRight, rgb] as const,
      );
    expect(await edge(false, [0x4f, 0xc3, 0xf7])).toBeGreaterThan(30);
    expect(await edge(true, [0xff, 0xb7, 0x4d])).toBeGreaterThan(30);
    await byId(`${plot}-log`).click();
    await poll(() => attr(plot, 'data-log')).toBe('true');
    // PNG: twice the plot's pixels, plus a title above and the legend below.
    const { width, height } = await page.locator(canvas).evaluate((c: HTMLCanvasElement) => ({ width: c.width, height: c.height }));
    const pngDownload = page.waitForEvent('download');
    await byId(`${plot}-png`).click();
    const png = readFileSync((await (await pngDownload).path())!);
    expect(png.readUInt32BE(16)).toBeGreaterThanOrEqual(2 * width);
    expect(png.readUInt32BE(20)).toBeGreaterThan(2 * height + 60);
    // X–Y: temperature over pressure.
    await menu('menu-figures', 'menu-figures-plot');
    await byId('plot-dialog-x').selectOption('17_TANK-PFUT');
    await byId('plot-dialog-column-17_TANK-TFUT').check();
    await byId('plot-dialog-create').click();
    const xy = page.locator('[data-testid^="plot-"][data-testid$="-title"]').last();
    await poll(() => xy.textContent()).toMatch(/17_TANK-TFUT.* vs 17_TANK-PFUT/);
    const xyId = (await xy.getAttribute('data-testid'))!.replace(/-title$/, '');
    await poll(() => countColour(`[data-testid="${xyId}"] canvas`, [0x4f, 0xc3, 0xf7])).toBeGreaterThan(50);
    await menu('menu-figures', 'menu-figures-live');
  });

  it('CSV exports every row of a long run although the page keeps a thinned copy; the plot layout survives a reload and saves as JSON (4, 14)', async () => {
    // The page keeps about 5 rows of the 300 steps; the result table has more.
    await fresh('?telemetry-budget=400');
    await byId('stop-at').fill('300');
    await byId('stop-at').press('Enter');
    await byId('speed').selectOption('fast');
    await byId('tool-run').click();
    await poll(() => byId('stop-at-note').textContent()).toBe('Held at step 300.');
    await menu('menu-figures', 'menu-figures-plot');
    expect(await page.locator('[data-testid^="plot-dialog-column-"]').evaluateAll((els) => els.map((e) => e.getAttribute('data-testid')).filter((t) => /MISSION/i.test(t!)))).toEqual([]);
    await byId('plot-dialog-cancel').click();
    const plot = await createPlot(['20_ENGINE-THRUST']);
    const csvDownload = page.waitForEvent('download');
    await byId(`${plot}-csv`).click();
    const csv = readFileSync((await (await csvDownload).path())!, 'utf8').trim().split('\n');
    expect(csv[0]).toBe('Mission Time,20_ENGINE-THRUST [N]');
    // Every row of osk-sim's table for the same steps, in the table's own digits.
    const cliOut = join(dir, 'cli300.txt');
    expect(spawnSync(process.execPath, [join(ROOT, 'bin/osk-sim.mjs'), DEFAULT_INPUT, cliOut, '--steps', '300', '--quiet']).status).toBe(0);
    const lines = readFileSync(cliOut, 'utf8').split('\n');
    const head = lines.findIndex((l) => l.startsWith('Mission Time\t'));
    const col = lines[head]!.split('\t').indexOf('20_ENGINE-THRUST');
    const rows: string[] = [];
    for (const l of lines.slice(head + 1)) {
      if (l.trim() === '') break;
      const cells = l.split('\t');
      if (cells[0]!.startsWith('1970-') || rows.at(-1)?.startsWith(`${cells[0]},`)) continue;
      rows.push(`${cells[0]},${cells[col]!.trim()}`);
    }
    expect(rows.length).toBeGreaterThan(8);
    expect(csv.slice(1)).toEqual(rows);
    const xy = await createPlot(['17_TANK-PFUT']);
    await byId(`${xy}-time`).click();
    const titles = () => page.locator('[data-testid^="plot-"][data-testid$="-title"]').allTextContents();
    const before = await titles();
    await loaded();
    await poll(titles).toEqual(before);
    expect(await page.locator('[data-testid^="plot-"][data-time="utc"]').count()).toBe(1);
    const jsonDownload = page.waitForEvent('download');
    await menu('menu-panels', 'menu-panels-save-plots');
    const json = readFileSync((await (await jsonDownload).path())!, 'utf8');
    expect(JSON.parse(json).plots.map((p: { headers: string[] }) => p.headers)).toEqual([['20_ENGINE-THRUST'], ['17_TANK-PFUT']]);
    for (const id of await page.locator('[data-testid^="plot-"][data-testid$="-close"]').evaluateAll((els) => els.map((e) => e.getAttribute('data-testid')!))) await byId(id).click();
    expect(await titles()).toEqual([]);
    const layout = join(dir, 'layout.json');
    writeFileSync(layout, json);
    await menu('menu-panels', 'menu-panels-load-plots');
    await byId('layout-input').setInputFiles(layout);
    await poll(async () => (await titles()).length).toBe(2);
  });

  it('every panel draws the same sample at full speed; the 3D view has presets and the Sun (11, 12)', async () => {
    await loaded();
    await byId('speed').selectOption('fast');
    await byId('tool-run').click();
    await poll(async () => Number((await byId('run-state-rtf').textContent())?.replace('×', ''))).toBeGreaterThan(50);
    for (let k = 0; k < 5; k++) {
      const seen = await page.evaluate(() => {
        const text = (id: string) => document.querySelector(`[data-testid="${id}"]`)!.textContent!;
        const row = [...document.querySelectorAll('[data-testid="log-values"] tbody tr')].find((r) => r.firstElementChild!.textContent === 'Mission Time')!;
        return { header: text('run-state-time'), step: text('run-state-step'), view: text('view3d-time'), values: row.children[1]!.textContent! };
      });
      expect(seen.view.startsWith(`${seen.header}   step ${seen.step}   `)).toBe(true);
      expect(seen.values).toBe(seen.header);
      await page.waitForTimeout(150);
    }
    await byId('view3d-earth').click();
    const area = await page.locator('[data-testid="view3d-canvas"]').evaluate((c: HTMLCanvasElement) => c.width * c.height);
    await poll(async () => (await canvasVariety('[data-testid="view3d-canvas"]', [5, 8, 11])).filled).toBeGreaterThan(area * 0.12);
    // The Sun's direction: a yellow arrow from the Earth.
    await poll(() => countColour('[data-testid="view3d-canvas"]', [0xff, 0xd5, 0x4f], 30)).toBeGreaterThan(20);
    // Fit moves the camera: the image changes (drawn by the 3D view's worker).
    await command('stop');
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    await page.waitForTimeout(300);
    const earth = await canvasHash('[data-testid="view3d-canvas"]');
    await byId('view3d-fit').click();
    await poll(() => canvasHash('[data-testid="view3d-canvas"]')).not.toBe(earth);
    await byId('view3d-reset').click();
  });

  it('a failed Connect keeps the in-page simulation, its file and plots; remote controls say why they are off (7, 8)', async () => {
    const plotsBefore = await page.locator('[data-testid^="plot-"][data-testid$="-title"]').count();
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    await page.waitForTimeout(600);
    const stepBefore = await byId('run-state-step').textContent();
    const closed = await new Promise<number>((resolve) => {
      const srv = createServer().listen(0, '127.0.0.1', () => {
        const port = (srv.address() as AddressInfo).port;
        srv.close(() => resolve(port));
      });
    });
    await menu('menu-simulator', 'menu-simulator-connect');
    await byId('connect-url').fill(`ws://127.0.0.1:${closed}/`);
    await byId('connect-ok').click();
    await poll(() => byId('log').textContent()).toContain('Back to the in-page simulator.');
    expect(await byId('source').textContent()).toMatch(/^Rocket-Stage-Simulation\.xml · .*in-page worker$/);
    // The header shows the remote's empty status until the next frame draws the local one.
    await poll(() => byId('run-state-step').textContent()).toBe(stepBefore);
    expect(await page.locator('[data-testid^="plot-"][data-testid$="-title"]').count()).toBe(plotsBefore);
    expect(await page.locator('[data-testid^="plot-"]:visible').count()).toBeGreaterThan(0);
    expect(await command('get 20_Engine thrust')).toMatch(/^\[GET\] Command successful/);
  });

  it('logged no page errors (but the refused socket of the failed Connect)', () => {
    expect(app.pageErrors.filter((e) => !/ERR_CONNECTION_REFUSED/.test(e))).toEqual([]);
  });
});
