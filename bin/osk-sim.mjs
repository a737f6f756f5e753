#!/usr/bin/env node
// The CLI is bundled by `npm run build:cli` (run by npm ci/install through `prepare`) into one
// function expression, compiled here with the V8 code cache that the build's training runs wrote:
// what a run uses is neither parsed nor compiled again. V8 itself checks only the cache's version,
// its flags and the text's length, so the cache starts with a copy of the bundle it was made from,
// compared byte for byte (a hash would load node:crypto: ~6 ms of a run). A missing, stale or
// rejected cache costs only time.
import { createRequire } from 'node:module';

// Builtins through require: an import reads every export of one, which loads fs's streams and
// buffer's File (~1.5 ms of a run).
const require = createRequire(import.meta.url);
const { isAscii } = require('node:buffer');
const { readFileSync, renameSync, writeFileSync } = require('node:fs');
const { dirname } = require('node:path');
const { fileURLToPath } = require('node:url');
const { Script } = require('node:vm');

// A young generation that does not grow: on a VM each new page costs a fault (~10 us; ~1,400
// fewer in a 731-step run), and what a run allocates dies young, so the extra scavenges are
// cheap. Set before the compile: the code cache is only taken under the flags it was made with.
require('node:v8').setFlagsFromString('--semi-space-growth-factor=1');

const bundle = fileURLToPath(new URL('../dist/osk-sim.cjs', import.meta.url));
const cacheFile = `${bundle}.cache`;
let bytes;
try {
  bytes = readFileSync(bundle);
} catch {
  process.stderr.write('osk-sim: the CLI is not built yet; run "npm run build:cli" (or npm ci) first.\n');
  process.exit(2);
}
let cachedData;
try {
  const cache = readFileSync(cacheFile);
  if (cache.length > bytes.length && bytes.equals(cache.subarray(0, bytes.length))) cachedData = cache.subarray(bytes.length);
} catch {
  // No cache: compiled from the text.
}
// The build keeps the bundle ASCII; latin1 then decodes the same text without UTF-8's checks.
const script = new Script(bytes.toString(isAscii(bytes) ? 'latin1' : 'utf8'), { filename: bundle, cachedData });
if (process.env.OSK_SIM_WRITE_CODE_CACHE) {
  // After the run: the cache then holds every function the run compiled, not only the top level.
  // Renamed into place: an interrupted build leaves no half-written cache.
  process.on('exit', () => {
    writeFileSync(`${cacheFile}.tmp`, Buffer.concat([bytes, script.createCachedData()]));
    renameSync(`${cacheFile}.tmp`, cacheFile);
  });
}
// Called as Node calls a CommonJS module, so the bundle runs as it would under `require`.
const module = { exports: {} };
script.runInThisContext()(module.exports, createRequire(bundle), module, bundle, dirname(bundle));
