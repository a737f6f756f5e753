// Bundles the node entry points (CLI, benchmarks) so osk-sim starts fast with plain node.
import { build } from 'esbuild';
import { existsSync, readdirSync, rmSync } from 'node:fs';

// Chunk names carry a content hash: drop the previous build's, which nothing imports any more.
if (existsSync('dist')) {
  for (const f of readdirSync('dist', { withFileTypes: true }).filter((e) => e.isFile() && e.name.startsWith('chunk-'))) rmSync(`dist/${f.name}`);
}

await build({
  entryPoints: { 'osk-sim': 'src/cli/osk-sim.ts', bench: 'scripts/bench.ts', 'bench-server': 'scripts/bench-server.ts', 'sweep-thread': 'src/sweep/thread.ts', 'bench-sweep': 'scripts/bench-sweep.ts' },
  outdir: 'dist',
  outExtension: { '.js': '.mjs' },
  bundle: true,
  platform: 'node',
  format: 'esm',
  target: 'node20',
  sourcemap: true,
  logLevel: 'warning',
  // A run loads only what it uses: the sweep, queue, parquet, server and console stacks are
  // dynamic imports, split into chunks of their own.
  splitting: true,
  chunkNames: 'chunk-[hash]',
  // ws's optional native helpers are not installed; ws falls back to JS. BullMQ (and its Redis
  // client) load from node_modules, only for a distributed sweep.
  external: ['bufferutil', 'utf-8-validate', 'bullmq', 'ioredis'],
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
