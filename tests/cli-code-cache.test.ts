/**
 * bin/osk-sim.mjs compiles the bundle with the code cache the build wrote; it works from any
 * directory, and with a missing, stale, damaged or rejected cache (only slower).
 */
import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeEach, describe, expect, it } from 'vitest';
import { FIXTURES, ROOT, tempDir } from './helpers/cli.js';

const INPUT = join(FIXTURES, 'engine-off-2012', 'input.xml');
const ARGS = ['--steps', '30', '--physics', 'osk-3.7'];

// A copy of the CLI (bin and bundle) whose cache each test may damage.
const copy = tempDir();
const bundle = join(copy, 'dist/osk-sim.cjs');
const cache = `${bundle}.cache`;
const built = readFileSync(join(ROOT, 'dist/osk-sim.cjs'));
const builtCache = readFileSync(join(ROOT, 'dist/osk-sim.cjs.cache'));
mkdirSync(join(copy, 'bin'));
mkdirSync(join(copy, 'dist'));
copyFileSync(join(ROOT, 'bin/osk-sim.mjs'), join(copy, 'bin/osk-sim.mjs'));

/** Runs the copy from `cwd`; returns stderr and the table without its wall-clock lines. */
function run(cwd: string, nodeFlags: readonly string[] = []): { status: number | null; stderr: string; table: string } {
  const out = join(copy, 'out.txt');
  rmSync(out, { force: true });
  const r = spawnSync(process.execPath, [...nodeFlags, join(copy, 'bin/osk-sim.mjs'), INPUT, out, ...ARGS], { encoding: 'utf8', cwd });
  const table = existsSync(out) ? readFileSync(out, 'utf8').replace(/^(Start time|End time|Simulation duration):.*$/gm, '') : '';
  return { status: r.status, stderr: r.stderr, table };
}

// The same length as the built bundle: V8 alone would take the cache for it.
const edited = Buffer.from(built.toString().replace('s simulated, ', 'S SIMULATED, '));
/** V8's part of the cache, after the copy of the bundle it was made from. */
const v8Data = builtCache.subarray(built.length);

const reference = (() => {
  writeFileSync(bundle, built);
  rmSync(cache, { force: true });
  return run(ROOT);
})();

beforeEach(() => {
  writeFileSync(bundle, built);
  writeFileSync(cache, builtCache);
});

describe('osk-sim code cache', () => {
  it('runs from any directory with the same table as without a cache', () => {
    expect(reference.status).toBe(0);
    expect(reference.table).toMatch(/Mission Time/);
    for (const cwd of ['/', join(copy, 'dist')]) expect(run(cwd).table).toBe(reference.table);
  });

  it('is taken by V8: the cache is the code (with a forged header, the old text runs)', () => {
    writeFileSync(bundle, edited);
    writeFileSync(cache, Buffer.concat([edited, v8Data]));
    expect(run(copy).stderr).toMatch(/ s simulated, /);
  });

  it('is not used for a bundle it was not made from, even one of the same length', () => {
    expect(builtCache.subarray(0, built.length).equals(built)).toBe(true);
    writeFileSync(bundle, edited);
    expect(run(copy).stderr).toMatch(/ S SIMULATED, /);
    // Nor with the copy alone (no V8 data after it).
    writeFileSync(cache, edited);
    expect(run(copy).stderr).toMatch(/ S SIMULATED, /);
  });

  it('runs without a cache, with a damaged one, and under other V8 flags (V8 rejects the cache)', () => {
    rmSync(cache);
    expect(run(copy).table).toBe(reference.table);
    writeFileSync(cache, Buffer.concat([built, Buffer.alloc(5000, 7)]));
    expect(run(copy).table).toBe(reference.table);
    writeFileSync(cache, builtCache.subarray(0, built.length + 1000));
    expect(run(copy).table).toBe(reference.table);
    writeFileSync(cache, builtCache.subarray(0, 1000));
    expect(run(copy).table).toBe(reference.table);
    writeFileSync(cache, builtCache);
    const flagged = run(copy, ['--max-lazy']);
    expect(flagged.status).toBe(0);
    expect(flagged.table).toBe(reference.table);
  });

  it('says how to build when the bundle is missing', () => {
    rmSync(bundle);
    const r = run(copy);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/the CLI is not built yet; run "npm run build:cli"/);
  });
});
