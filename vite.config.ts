/**
 * The browser MMI: index.html at the repository root, built to dist/app (dist/osk-sim.mjs and
 * friends are the CLI bundle, built by scripts/build-cli.mjs). The simulator runs in a module
 * Web Worker; the bundled examples come from work/ at build time.
 */
import { defineConfig } from 'vite';

export default defineConfig({
  root: '.',
  base: './',
  publicDir: false,
  build: {
    outDir: 'dist/app',
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 2000,
  },
  worker: { format: 'es' },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
});
