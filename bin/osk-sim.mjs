#!/usr/bin/env node
// The CLI is bundled by `npm run build:cli` (run by npm ci/install through `prepare`) into one
// classic script, compiled here with the V8 code cache that the build's training runs wrote:
// what a run uses is neither parsed nor compiled again. The cache starts with the SHA-1 of the
// bundle it was made from; V8 itself checks only its version, its flags and the text's length.
// A missing, stale or rejected cache costs only time.
import { createHash } from 'node:crypto';
import { readFileSync, renameSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Script } from 'node:vm';

const bundle = fileURLToPath(new URL('../dist/osk-sim.cjs', import.meta.url));
const cacheFile = `${bundle}.cache`;
let text;
try {
  text = readFileSync(bundle);
} catch {
  process.stderr.write('osk-sim: the CLI is not built yet; run "npm run build:cli" (or npm ci) first.\n');
  process.exit(2);
}
const hash = createHash('sha1').update(text).digest();
let cachedData;
try {
  const cache = readFileSync(cacheFile);
  if (cache.subarray(0, hash.length).equals(hash)) cachedData = cache.subarray(hash.length);
} catch {
  // No cache: compiled from the text.
}
// Node's CommonJS wrapper, so the bundle runs as `node dist/osk-sim.cjs` would run it.
const script = new Script(`(function (exports, require, module, __filename, __dirname) {${text.toString()}\n})`, { filename: bundle, cachedData });
if (process.env.OSK_SIM_WRITE_CODE_CACHE) {
  // After the run: the cache then holds every function the run compiled, not only the top level.
  // Renamed into place: an interrupted build leaves no half-written cache.
  process.on('exit', () => {
    writeFileSync(`${cacheFile}.tmp`, Buffer.concat([hash, script.createCachedData()]));
    renameSync(`${cacheFile}.tmp`, cacheFile);
  });
}
const module = { exports: {} };
script.runInThisContext()(module.exports, createRequire(bundle), module, bundle, dirname(bundle));
