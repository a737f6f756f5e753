// Bundles the node entry points (CLI, benchmarks) so osk-sim starts fast with plain node.
import { build } from 'esbuild';
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, rmSync } from 'node:fs';
import { devNull } from 'node:os';

// Chunk names carry a content hash: drop the previous build's, which nothing imports any more.
// The code cache goes before its bundle is rewritten: it must never outlive it.
if (existsSync('dist')) {
  for (const f of readdirSync('dist', { withFileTypes: true }).filter((e) => e.isFile() && /^(chunk-|osk-sim\.|lib-)/.test(e.name))) rmSync(`dist/${f.name}`);
}

const EXTERNAL = ['bufferutil', 'utf-8-validate', 'bullmq', 'ioredis'];
// Only `osk-sim sweep|worker` (Ajv, yaml, hyparquet-writer) and --serve (ws) use these: half of
// the bundle's text. Each is a bundle of its own, dist/lib-<name>.cjs, that the CLI bundle requires
// when such a mode imports it, so a run neither reads nor compares nor deserialises them.
const LAZY_PACKAGES = ['ajv', 'yaml', 'hyparquet-writer', 'ws'];
// No comments: the text stays ASCII (a one-byte string for V8) and 30 % smaller; names stay.
const cjsOptions = { outdir: 'dist', outExtension: { '.js': '.cjs' }, bundle: true, platform: 'node', format: 'cjs', target: 'node20', minifyWhitespace: true, logLevel: 'warning' };

// osk-sim is one function expression, which bin/osk-sim.mjs compiles with V8's code cache (ES
// modules cannot take one in Node 20) and calls with the CommonJS module arguments: the bin does
// not build a second copy of the text around it. The sweep, queue, parquet, server and console
// stacks stay lazy: esbuild runs a dynamically imported module's top level only when it is imported.
await build({
  ...cjsOptions,
  entryPoints: { 'osk-sim': 'src/cli/osk-sim.ts' },
  sourcemap: true,
  // ws's optional native helpers are not installed; ws falls back to JS. BullMQ (and its Redis
  // client) load from node_modules, only for a distributed sweep.
  external: EXTERNAL,
  plugins: [
    {
      name: 'lazy-packages',
      setup(b) {
        b.onResolve({ filter: new RegExp(`^(${LAZY_PACKAGES.join('|')})$`) }, (a) => ({ path: `./lib-${a.path}.cjs`, external: true }));
      },
    },
  ],
  // The sweep's thread pool finds dist/sweep-thread.mjs next to this bundle.
  define: { 'import.meta.url': '__oskBundleUrl' },
  banner: { js: "(function (exports, require, module, __filename, __dirname) {var __oskBundleUrl = require('node:url').pathToFileURL(__filename).href;" },
  footer: { js: '})' },
});

await build({ ...cjsOptions, entryPoints: Object.fromEntries(LAZY_PACKAGES.map((p) => [`lib-${p}`, p])), external: EXTERNAL });

await build({
  entryPoints: { bench: 'scripts/bench.ts', 'bench-server': 'scripts/bench-server.ts', 'sweep-thread': 'src/sweep/thread.ts', 'bench-sweep': 'scripts/bench-sweep.ts' },
  outdir: 'dist',
  outExtension: { '.js': '.mjs' },
  bundle: true,
  platform: 'node',
  format: 'esm',
  target: 'node20',
  sourcemap: true,
  logLevel: 'warning',
  splitting: true,
  chunkNames: 'chunk-[hash]',
  external: EXTERNAL,
  banner: { js: "import { createRequire as __oskCreateRequire } from 'node:module'; const require = __oskCreateRequire(import.meta.url);" },
});

// The UI benchmark drives vite and Chromium; those stay node_modules imports.
await build({
  entryPoints: { 'bench-ui': 'scripts/bench-ui.ts', 'bench-sweep-ui': 'scripts/bench-sweep-ui.ts' },
  outdir: 'dist',
  outExtension: { '.js': '.mjs' },
  bundle: true,
  packages: 'external',
  platform: 'node',
  format: 'esm',
  target: 'node20',
  logLevel: 'warning',
});

// Training runs for the code cache: each run compiles with the cache so far and writes it again
// with what it compiled itself, so the cache holds the functions of both physics profiles, the
// engine and an input error. Without the fixtures (or if a run fails) osk-sim works, only slower.
const TRAINING = [
  ['tests/fixtures/engine-off-2012/input.xml', devNull, '--steps', '731', '--physics', 'osk-3.7'],
  ['tests/fixtures/engine-on-factor10/input.xml', devNull, '--steps', '300', '--physics', 'corrected'],
  ['tests/fixtures/bad/truncated.xml', devNull],
];
for (const args of TRAINING) {
  if (!existsSync(args[0])) continue;
  spawnSync(process.execPath, ['bin/osk-sim.mjs', ...args, '--quiet'], { stdio: 'ignore', env: { ...process.env, OSK_SIM_WRITE_CODE_CACHE: '1' } });
}
