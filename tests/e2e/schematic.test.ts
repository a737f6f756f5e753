/**
 * The schematic and the input editor in real headless Chromium: the stage drawn from its
 * connections with live colours, the variable sheet, the editor's diagnostics and completion,
 * Apply, and a system built from the palette that runs. Counts come from the input text.
 *
 * UPDATE_SCREENSHOT=1 writes the mid-burn schematic to docs/schematic.png (for the README).
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import * as ui from '../helpers/app-harness.js';
import { appForFile, ROOT, type App } from '../helpers/app-harness.js';
import { standardLibrary } from '../../worker/models/index.js';
import { allVariables } from '../../worker/kernel/model.js';

const STAGE_TEXT = readFileSync(join(ROOT, 'work/Rocket-Stage-Simulation.xml'), 'utf8');
const STAGE = STAGE_TEXT.replace(/<!--[\s\S]*?-->/g, '');
const TANK = standardLibrary.get('org.opensimkit.models.rocketpropulsion.TankT1')!;

let app: App;
let page: Page;

appForFile((a) => {
  app = a;
  page = a.page;
}, 400_000);

const byId = (id: string) => page.getByTestId(id);
const poll = <T>(fn: () => T | Promise<T>, timeout = 20_000) => expect.poll(fn, { timeout, interval: 50 });
const menu = (menuId: string, itemId: string) => ui.menu(page, menuId, itemId);
const nodes = () => page.locator('[data-testid^="schematic-node-"]');
const connections = () => page.locator('[data-testid^="schematic-edge-"]:not([data-kind="signal"])');

/** The colour drawn at the middle of a line, read back from the SVG rendered into a canvas. */
function lineColour(edgeId: string): Promise<string> {
  return page.evaluate(async (id) => {
    const svgEl = document.querySelector<SVGSVGElement>('[data-testid="schematic-svg"]')!;
    const path = document.querySelector<SVGPathElement>(`[data-testid="schematic-edge-${id}"] .stroke`)!;
    const box = svgEl.getBoundingClientRect();
    const mid = path.getPointAtLength(path.getTotalLength() / 4).matrixTransform(path.getScreenCTM()!);
    const copy = svgEl.cloneNode(true) as SVGSVGElement;
    copy.setAttribute('width', String(box.width));
    copy.setAttribute('height', String(box.height));
    const img = new Image();
    img.src = URL.createObjectURL(new Blob([new XMLSerializer().serializeToString(copy)], { type: 'image/svg+xml' }));
    await img.decode();
    const c = document.createElement('canvas');
    c.width = box.width;
    c.height = box.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    // The most saturated pixel around that point: the line, not the dark background or its core.
    const d = ctx.getImageData(Math.round(mid.x - box.left) - 4, Math.round(mid.y - box.top) - 4, 9, 9).data;
    let best = [0, 0, 0];
    for (let i = 0; i < d.length; i += 4) {
      const px = [d[i]!, d[i + 1]!, d[i + 2]!];
      if (Math.max(...px) - Math.min(...px) > Math.max(...best) - Math.min(...best)) best = px;
    }
    return best.join(',');
  }, edgeId);
}

describe('schematic and input editor', () => {
  it('draws the stage: every model, every connection, no overlaps', async () => {
    await page.goto(app.url);
    await poll(() => byId('log').textContent()).toContain('Loaded Rocket-Stage-Simulation.xml');
    await menu('menu-figures', 'menu-figures-schematic');
    const models = STAGE.match(/<model\s+name=/g)!.length;
    expect(models).toBe(24);
    await poll(() => nodes().count()).toBe(models);
    expect(await connections().count()).toBe(STAGE.match(/<connection\s+name=/g)!.length);
    expect(await page.locator('[data-testid^="schematic-edge-"][data-kind="signal"]').count()).toBe(STAGE.match(/<subscriber\s/g)!.length);
    expect(await page.locator('[data-testid^="schematic-group-"]').count()).toBe(STAGE.match(/<mesh\s+name=/g)!.length);
    expect(await page.locator('[data-testid="schematic-node-17_Tank"]').getAttribute('data-class')).toBe('TankT1');
    const boxes = await page.$$eval('[data-testid^="schematic-node-"] > .frame', (els) => els.map((e) => e.getBoundingClientRect().toJSON() as DOMRect));
    for (let i = 0; i < boxes.length; i++) {
      for (let j = i + 1; j < boxes.length; j++) {
        const [a, b] = [boxes[i]!, boxes[j]!];
        expect(a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom, `symbols ${i} and ${j} overlap`).toBe(false);
      }
    }
    // The SVG export is a standalone drawing of the same symbols.
    const downloading = page.waitForEvent('download');
    await byId('schematic-export').click();
    const file = await downloading;
    expect(file.suggestedFilename()).toBe('Rocket-Stage-Simulation-schematic.svg');
    const exported = readFileSync((await file.path())!, 'utf8');
    expect(exported).toMatch(/^<svg [^>]*xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
    expect(exported.match(/data-testid="schematic-node-/g)!.length).toBe(models);
    expect(exported).toContain('<style>');
  });

  it('colours the lines live as the burn runs', async () => {
    const before = await lineColour('00_PureGasDat');
    await byId('speed').selectOption('fast');
    await byId('stop-at').fill('40');
    await byId('stop-at').press('Enter');
    await menu('menu-file', 'menu-file-run');
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    await poll(() => byId('schematic-legend-range').isVisible()).toBe(true);
    const early = await lineColour('00_PureGasDat');
    expect(early).not.toBe(before);
    // Mid-burn: the valve shows its opening, the engine its thrust.
    expect(await page.locator('[data-testid="schematic-node-18_FluidFlowValve"] .badge').textContent()).toMatch(/^opening \d+ %$/);
    expect(await page.locator('[data-testid="schematic-node-20_Engine"] .badge').textContent()).toMatch(/^thrust [\d.]+ kN$/);
    if (process.env['UPDATE_SCREENSHOT']) await byId('schematic').screenshot({ path: join(ROOT, 'docs/schematic.png') });
    const pausedAt = Number(await byId('run-state-step').textContent());
    await byId('stop-at').fill('220');
    await byId('stop-at').press('Enter');
    await ui.command(page, 'resume');
    // Right after the command the header may still show the first pause: wait for a later one.
    const pausedLater = async () => (await byId('run-state-state').textContent()) === 'PAUSED' && Number(await byId('run-state-step').textContent()) > pausedAt;
    await poll(pausedLater).toBe(true);
    const later = await lineColour('00_PureGasDat');
    expect(later).not.toBe(early);
  });

  it('opens the variable sheet of 17_Tank; a set from it changes what get returns', async () => {
    await byId('schematic-node-17_Tank').click();
    await poll(() => byId('schematic-sheet-title').textContent()).toBe('17_Tank');
    expect(await page.locator('[data-testid^="schematic-sheet-var-"]').count()).toBe(Object.keys(allVariables(TANK.descriptor)).length);
    expect(await page.locator('[data-testid="schematic-sheet-var-poxt"] .unit').textContent()).toBe('bar');
    expect(await page.locator('[data-testid="schematic-sheet-var-mfoutFuel"] .unit').textContent()).toBe('kg/s');
    await poll(() => page.locator('[data-testid="schematic-sheet-value-poxt"] span').textContent()).toMatch(/^\d+\.\d+/);
    await byId('schematic-sheet-input-SPWKO').fill('912.5');
    await byId('schematic-sheet-input-SPWKO').press('Enter');
    await poll(() => byId('schematic-sheet-reply').textContent()).toContain('successful');
    expect(await ui.command(page, 'get 17_Tank SPWKO')).toContain('== "912.5"');
    await byId('schematic-sheet-help-button').click();
    await poll(() => byId('schematic-sheet-help').textContent()).toContain('SPWKO');
    await byId('schematic-sheet-close').click();
  });

  it('edits the input: diagnostics at the line within a second, completion of variables, Apply', async () => {
    await menu('menu-file', 'menu-file-edit');
    // Saved unmodified: the same bytes as the file.
    await page.locator('.cm-line').first().waitFor();
    const saving = page.waitForEvent('download');
    await byId('editor-download').click();
    expect(readFileSync((await (await saving).path())!).equals(readFileSync(join(ROOT, 'work/Rocket-Stage-Simulation.xml')))).toBe(true);
    const leaving = () => page.evaluate(() => !window.dispatchEvent(new Event('beforeunload', { cancelable: true })));
    expect(await leaving()).toBe(false);
    const line = page.locator('.cm-line', { hasText: 'name="00_HPBottle" class=' });
    await line.click();
    await page.keyboard.press('End');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('Backspace');
    // From the key press to the message on screen, timed in the page.
    const latency = page.evaluate(
      () =>
        new Promise<number>((resolve) => {
          const out = document.querySelector('[data-testid="editor-diagnostics"]')!;
          let t0 = performance.now();
          document.addEventListener('keydown', () => (t0 = performance.now()), { capture: true, once: true });
          const obs = new MutationObserver(() => {
            if (!out.textContent!.includes('unknown model class')) return;
            obs.disconnect();
            resolve(performance.now() - t0);
          });
          obs.observe(out, { childList: true, subtree: true, characterData: true });
        }),
    );
    await page.keyboard.type('2');
    expect(await latency).toBeLessThan(1000);
    const lineNo = STAGE_TEXT.split('\n').findIndex((l) => l.includes('name="00_HPBottle" class=')) + 1;
    expect(await byId('editor-diagnostics').textContent()).toContain(`line ${lineNo}, column `);
    expect(await byId('editor-diagnostics').textContent()).toContain('unknown model class "org.opensimkit.models.rocketpropulsion.HPBottleT2"');
    expect(await page.locator('.cm-lintRange-error').textContent()).toBe('org.opensimkit.models.rocketpropulsion.HPBottleT2');
    await page.keyboard.press('Backspace');
    await page.keyboard.type('1');
    await poll(() => byId('editor-diagnostics').textContent()).toContain('No problems');
    // Unsaved edits are asked about on leaving the page.
    await page.keyboard.type(' ');
    await poll(() => byId('editor-state').getAttribute('data-dirty')).toBe('true');
    expect(await leaving()).toBe(true);
    await page.keyboard.press('Backspace');

    // Completion of <variable name=" with the class's variables, units shown.
    await page.locator('.cm-line', { hasText: '<variable name="volume"' }).first().click();
    await page.keyboard.press('End');
    await page.keyboard.press('Enter');
    await page.keyboard.type('<variable name="');
    const options = page.locator('.cm-tooltip-autocomplete li');
    await poll(() => options.allTextContents()).toEqual(expect.arrayContaining([expect.stringMatching(/^ptotal.*bar/), expect.stringMatching(/^ttotal.*K/)]));
    await page.keyboard.press('Escape');
    for (let i = 0; i < 4 && (await byId('editor-state').getAttribute('data-dirty')) === 'true'; i++) await page.keyboard.press('Control+z');
    await poll(() => byId('editor-state').getAttribute('data-dirty')).toBe('false');

    // Apply of a lower pressure in both bottles: the plotted pressure starts from it.
    for (const bottle of [0, 1]) {
      await page.locator('.cm-line', { hasText: '<variable name="ptotal" unit="bar"' }).nth(bottle).click();
      await page.keyboard.press('End');
      for (const _ of '280.0</variable>') await page.keyboard.press('ArrowLeft');
      for (const _ of '280') await page.keyboard.press('Delete');
      await page.keyboard.type('150');
    }
    await byId('editor-apply').click();
    await poll(() => byId('log').textContent()).toMatch(/Loaded Rocket-Stage-Simulation\.xml[\s\S]*Loaded Rocket-Stage-Simulation\.xml/);
    await byId('stop-at').fill('3');
    await byId('stop-at').press('Enter');
    await menu('menu-file', 'menu-file-run');
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    const plot = await ui.createPlot(page, ['00_HPBOTTLE-PTOTAL']);
    // The plot's legend shows the value under the cursor.
    const over = (await page.locator(`[data-testid="${plot}"] .u-over`).boundingBox())!;
    await page.mouse.move(over.x + over.width * 0.02, over.y + over.height / 2);
    const value = page.locator(`[data-testid="${plot}"] .u-legend .u-series:nth-child(2) .u-value`);
    await poll(async () => Number((await value.textContent())!.replace(/[^\d.eE+-]/g, ''))).toBeLessThanOrEqual(1.5e7);
    expect(Number((await value.textContent())!.replace(/[^\d.eE+-]/g, ''))).toBeGreaterThan(1.4e7);
  });

  it('builds a system from the palette that loads and runs', async () => {
    await menu('menu-file', 'menu-file-new');
    await poll(() => byId('editor-state').textContent()).toContain('new-system.xml');
    await poll(() => nodes().count()).toBe(0);
    for (const cls of ['HPBottleT1', 'PipeT1', 'PRegT1', 'PipeT1', 'FilterT1']) {
      const before = await nodes().count();
      await byId('schematic-palette').selectOption({ label: cls });
      await poll(() => nodes().count()).toBe(before + 1);
    }
    // The filter goes again: selected on adding, deleted with the Delete button.
    await byId('schematic-delete').click();
    await poll(() => nodes().count()).toBe(4);
    const port = (id: string) => page.locator(`[data-testid="schematic-port-${id}"]`);
    const drag = async (from: string, to: string | { x: number; y: number }) => {
      const a = (await port(from).boundingBox())!;
      const b = typeof to === 'string' ? (await port(to).boundingBox())! : { ...to, width: 0, height: 0 };
      await page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
      await page.mouse.down();
      await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2, { steps: 4 });
      await page.mouse.up();
    };
    // Two outlets do not connect.
    await drag('00_HPBottle.outputPort', '01_Pipe.outputPort');
    await page.waitForTimeout(300);
    expect(await connections().count()).toBe(0);
    const links: [string, string][] = [
      ['00_HPBottle.outputPort', '01_Pipe.inputPort'],
      ['01_Pipe.outputPort', '02_PReg.inputPort'],
      ['02_PReg.outputPort', '03_Pipe.inputPort'],
    ];
    for (const [i, [a, b]] of links.entries()) {
      await drag(a, b);
      await poll(() => connections().count()).toBe(i + 1);
    }
    // The last outlet to empty space: an open end, venting.
    const svgBox = (await byId('schematic-svg').boundingBox())!;
    await drag('03_Pipe.outputPort', { x: svgBox.x + svgBox.width - 20, y: svgBox.y + 20 });
    await poll(() => connections().count()).toBe(4);
    await poll(() => byId('editor-diagnostics').textContent()).toContain('No problems');
    expect(await page.locator('.cm-content').textContent()).toContain('<to   model="null" port="open"/>');

    // Editing the XML redraws the schematic.
    await page.locator('.cm-line', { hasText: '<models>' }).click();
    await page.keyboard.press('End');
    await page.keyboard.press('Enter');
    await page.keyboard.insertText('<model name="Spare" class="org.opensimkit.models.rocketpropulsion.FilterT1"></model>');
    await poll(() => page.locator('[data-testid="schematic-node-Spare"]').count()).toBe(1);
    await page.keyboard.press('Control+z');
    await poll(() => page.locator('[data-testid="schematic-node-Spare"]').count()).toBe(0);
    expect(await connections().count()).toBe(4);

    await byId('editor-apply').click();
    await poll(() => byId('log').textContent()).toContain('Loaded new-system.xml');
    await byId('stop-at').fill('6');
    await byId('stop-at').press('Enter');
    await menu('menu-file', 'menu-file-run');
    await poll(() => byId('run-state-state').textContent()).toBe('PAUSED');
    await menu('menu-file', 'menu-file-shutdown');
    await poll(() => byId('run-state-state').textContent()).toBe('FINISHED');
    const downloading = page.waitForEvent('download');
    await menu('menu-results', 'menu-results-table');
    const table = readFileSync((await (await downloading).path())!, 'utf8');
    const lines = table.split('\n');
    const header = lines[lines.findIndex((l) => l.startsWith('Result-table')) + 1]!;
    expect(header.split('\t')).toEqual(['Mission Time', '00_HPBOTTLE-PTOTAL', '00_HPBOTTLE-TTOTAL', '00_HPBOTTLE-MTOTAL', '01_PIPE-POUT', '01_PIPE-TOUT', '02_PREG-POUT', '02_PREG-TOUT', '03_PIPE-POUT', '03_PIPE-TOUT']);
    const rows = lines.filter((l) => /^2010-/.test(l));
    expect(rows.length).toBeGreaterThanOrEqual(6);
    // Helium leaves the bottle through the open end.
    const bottle = rows.map((r) => Number(r.split('\t')[1]));
    expect(bottle.at(-1)!).toBeLessThan(bottle[0]!);
    expect(app.pageErrors).toEqual([]);
  });
});
