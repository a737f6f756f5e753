#!/usr/bin/env node
// The CLI is bundled by `npm run build:cli` (run by npm ci/install through `prepare`).
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const bundle = new URL('../dist/osk-sim.mjs', import.meta.url);
if (!existsSync(fileURLToPath(bundle))) {
  process.stderr.write('osk-sim: the CLI is not built yet; run "npm run build:cli" (or npm ci) first.\n');
  process.exit(2);
}
await import(bundle.href);
