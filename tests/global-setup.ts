// Tests that run the osk-sim process need the current bundle, not a stale one. A failed build
// is reported here; the tests that run the CLI then fail with their own messages.
import { spawnSync } from 'node:child_process';

export default function setup(): void {
  const r = spawnSync(process.execPath, ['scripts/build-cli.mjs'], { encoding: 'utf8' });
  if (r.status !== 0) process.stderr.write(`\nosk-sim bundle not built:\n${r.stderr}\n`);
}
