/**
 * The browser MMI in real headless Chromium (Debian's /usr/bin/chromium, driven by
 * playwright-core): builds the app with vite into a temporary folder, serves it on a free
 * loopback port, and offers the user-level actions and pixel probes that the e2e tests and
 * the UI benchmark share.
 */
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, extname, join, normalize } from 'node:path';
import { chromium, type Page } from 'playwright-core';
import { build } from 'vite';
import { afterAll, beforeAll } from 'vitest';

export const CHROMIUM = '/usr/bin/chromium';
/** The repository: the nearest folder above this file (or its bundle in dist/) with index.html. */
export const ROOT = findRoot(new URL('.', import.meta.url).pathname);

function findRoot(from: string): string {
  for (let dir = from; dir !== dirname(dir); dir = dirname(dir)) {
    if (existsSync(join(dir, 'index.html')) && existsSync(join(dir, 'package.json'))) return dir;
  }
  throw new Error(`no osk-web checkout above ${from}`);
}
const MIME: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json', '.png': 'image/png', '.svg': 'image/svg+xml' };

export interface App {
  readonly dir: string;
  readonly url: string;
  readonly page: Page;
  readonly pageErrors: string[];
  close(): Promise<void>;
}

export async function startApp(): Promise<App> {
  if (!existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: apt-get install -y chromium (.ci/run does this)`);
  const dir = mkdtempSync(join(tmpdir(), 'osk-e2e-'));
  const out = join(dir, 'app');
  await build({ root: ROOT, configFile: join(ROOT, 'vite.config.ts'), logLevel: 'warn', build: { outDir: out, emptyOutDir: true } });
  const server: Server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    const file = join(out, path.endsWith('/') ? `${path}index.html` : path);
    if (!file.startsWith(out) || !existsSync(file)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': MIME[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/`;
  // A profile on disk, as a user's browser has: an incognito context keeps the origin-private
  // file system in memory and refuses a long run's table after about 1.4 GB.
  const context = await chromium.launchPersistentContext(join(dir, 'profile'), {
    executablePath: CHROMIUM,
    // SwiftShader draws WebGL without a GPU.
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--enable-unsafe-swiftshader'],
    viewport: { width: 1600, height: 1000 },
    acceptDownloads: true,
  });
  const page = context.pages()[0] ?? (await context.newPage());
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && pageErrors.push(m.text()));
  // Nothing may be fetched from the network: every request must go to the app's own server.
  await context.route('**/*', (route) => (route.request().url().startsWith(url) ? route.continue() : route.abort()));
  return {
    dir,
    url,
    page,
    pageErrors,
    async close() {
      await context.close();
      server.close();
      rmSync(dir, { recursive: true, force: true });
    },
  };
}

const WAIT = { timeout: 20_000 };

/** Clicks a menu item through its menu, as a user would. */
export async function menu(page: Page, menuId: string, itemId: string): Promise<void> {
  await page.getByTestId(menuId).click();
  await page.getByTestId(itemId).click();
}

/** Types a command, presses Enter and returns its reply. */
export async function command(page: Page, line: string): Promise<string> {
  const replies = page.getByTestId('cmd-reply');
  const before = await replies.count();
  await page.getByTestId('cmd-input').fill(line);
  await page.getByTestId('cmd-input').press('Enter');
  await replies.nth(before).waitFor(WAIT);
  return (await replies.nth(before).textContent()) ?? '';
}

/** Opens Figures → Plot, ticks the columns, creates the plot and returns its test id. */
export async function createPlot(page: Page, headers: readonly string[]): Promise<string> {
  await menu(page, 'menu-figures', 'menu-figures-plot');
  await page.getByTestId('plot-dialog').waitFor(WAIT);
  for (const h of headers) await page.getByTestId(`plot-dialog-column-${h}`).check();
  const pngButtons = page.locator('[data-testid^="plot-"][data-testid$="-png"]');
  const before = await pngButtons.count();
  await page.getByTestId('plot-dialog-create').click();
  await pngButtons.nth(before).waitFor(WAIT);
  return (await pngButtons.nth(before).getAttribute('data-testid'))!.replace(/-png$/, '');
}

/** Pixels of a canvas (2D or WebGL) within `tol` of an RGB colour. */
export function countColour(page: Page, canvasSelector: string, rgb: readonly [number, number, number], tol = 40): Promise<number> {
  return page.evaluate(
    ([sel, [r, g, b], t]) => {
      const src = document.querySelector<HTMLCanvasElement>(sel as string);
      if (!src) return -1;
      const c = document.createElement('canvas');
      c.width = src.width;
      c.height = src.height;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(src, 0, 0);
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i]! - r) <= t && Math.abs(d[i + 1]! - g) <= t && Math.abs(d[i + 2]! - b) <= t) n++;
      }
      return n;
    },
    [canvasSelector, rgb, tol] as const,
  );
}

/** Distinct colours (quantised) and non-background pixels of a canvas. */
export function canvasVariety(page: Page, canvasSelector: string, background: readonly [number, number, number]): Promise<{ colours: number; filled: number }> {
  return page.evaluate(
    ([sel, [br, bg, bb]]) => {
      const src = document.querySelector<HTMLCanvasElement>(sel as string)!;
      const c = document.createElement('canvas');
      c.width = src.width;
      c.height = src.height;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(src, 0, 0);
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      const colours = new Set<number>();
      let filled = 0;
      for (let i = 0; i < d.length; i += 4) {
        colours.add(((d[i]! >> 4) << 8) | ((d[i + 1]! >> 4) << 4) | (d[i + 2]! >> 4));
        if (Math.abs(d[i]! - br) + Math.abs(d[i + 1]! - bg) + Math.abs(d[i + 2]! - bb) > 30) filled++;
      }
      return { colours: colours.size, filled };
    },
    [canvasSelector, background] as const,
  );
}

/** A digest of a canvas's pixels (2D, WebGL or drawn by a worker), to tell whether the drawing changed. */
export function canvasHash(page: Page, canvasSelector: string): Promise<number> {
  return page.evaluate((sel) => {
    const src = document.querySelector<HTMLCanvasElement>(sel)!;
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < d.length; i += 4) h = (Math.imul(h, 31) + d[i]! + 7 * d[i + 1]! + 13 * d[i + 2]!) | 0;
    return h;
  }, canvasSelector);
}

/** Animation frames per second the page manages over `ms`. */
export function measureFps(page: Page, ms: number): Promise<number> {
  return page.evaluate(
    (span) =>
      new Promise<number>((resolve) => {
        let frames = 0;
        const t0 = performance.now();
        const tick = () => {
          frames++;
          const dt = performance.now() - t0;
          if (dt < span) requestAnimationFrame(tick);
          else resolve((frames / dt) * 1000);
        };
        requestAnimationFrame(tick);
      }),
    ms,
  );
}

/** Milliseconds from pressing Enter on a command to its reply appearing, measured in the page. */
export function commandLatency(page: Page, line: string): Promise<number> {
  return page.evaluate(
    (text) =>
      new Promise<number>((resolve) => {
        const out = document.querySelector('[data-testid="cmd-output"]')!;
        const input = document.querySelector<HTMLInputElement>('[data-testid="cmd-input"]')!;
        const n = out.querySelectorAll('[data-testid="cmd-reply"]').length;
        const t0 = performance.now();
        const obs = new MutationObserver(() => {
          if (out.querySelectorAll('[data-testid="cmd-reply"]').length > n) {
            obs.disconnect();
            resolve(performance.now() - t0);
          }
        });
        obs.observe(out, { childList: true, subtree: true });
        input.value = text;
        input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
      }),
    line,
  );
}

/**
 * Starts the app once for the test file that calls it (beforeAll) and closes it after its last
 * test (afterAll); `started` receives it. A long first build may need more than the default time.
 */
export function appForFile(started: (app: App) => void, timeoutMs = 180_000): void {
  let app: App | undefined;
  beforeAll(async () => {
    app = await startApp();
    started(app);
  }, timeoutMs);
  afterAll(async () => {
    await app?.close();
  });
}
