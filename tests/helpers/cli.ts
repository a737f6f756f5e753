/** Runs the built osk-sim CLI as a process. */
import { spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('../../', import.meta.url));
export const FIXTURES = join(ROOT, 'tests/fixtures');
export const MJD_PIN = '23_Environment.timeOriginMJD=56114.54898148148';

export interface CliResult {
  readonly status: number | null;
  readonly stdout: string;
  readonly stderr: string;
  readonly ms: number;
}

export function runCli(args: readonly string[], input?: string): CliResult {
  const t0 = performance.now();
  const r = spawnSync(process.execPath, [join(ROOT, 'bin/osk-sim.mjs'), ...args], { encoding: 'utf8', input, cwd: ROOT, timeout: 60_000 });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr, ms: performance.now() - t0 };
}

export function tempDir(): string {
  return mkdtempSync(join(tmpdir(), 'osk-test-'));
}

/** Compares two OSK tables with the reference tool; returns its last line. */
export function tableDiff(ref: string, ours: string, rtol: number, atol = 1e-9): { pass: boolean; summary: string; output: string } {
  const r = spawnSync(process.execPath, [join(FIXTURES, 'osk-table-diff.mjs'), ref, ours, '--rtol', String(rtol), '--atol', String(atol)], { encoding: 'utf8' });
  const out = `${r.stdout}${r.stderr}`;
  const last = out.trim().split('\n').pop() ?? '';
  return { pass: r.status === 0, summary: last, output: out };
}
