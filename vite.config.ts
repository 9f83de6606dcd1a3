// Vite config for the web app: two pages (the app and the minimal-chrome embed), the policies/
// folder served and copied into dist/, onnxruntime-web left un-prebundled so its wasm URL resolves.
// The policies plugin serves the repository's policies/ at /policies/ in `vite` (dev) and copies it
// into the build, adding policies/manifest.json (the files present), so the page can tell "not
// shipped" from "broken" without requesting missing files (src/ui/runtime/policyLoader.ts reads it).
// The PWA plugin builds our service worker (src/ui/app/sw.ts, build only) with its precache list.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

/** Name of the generated listing (not a file in policies/). */
const MANIFEST_NAME = 'manifest.json';

/** The files the page may fetch from policies/ (nothing else there is served or copied). */
const SERVED_FILES = new Set([
  'catch.onnx',
  'catch.json',
  'throw.onnx',
  'throw.json',
  'env-spec.json',
]);

function isServed(name: string): boolean {
  return SERVED_FILES.has(name);
}

function contentType(name: string): string {
  return name.endsWith('.json') ? 'application/json' : 'application/octet-stream';
}

/** The serving plugin; exported for its unit test (tests/build/policiesPlugin.test.ts). */
export function policiesPlugin(policiesDir: string): Plugin {
  const dir = resolve(policiesDir);
  const listFiles = (): string[] =>
    existsSync(dir)
      ? readdirSync(dir).filter((n) => isServed(n) && statSync(join(dir, n)).isFile())
      : [];
  const manifest = (): string =>
    JSON.stringify({ files: listFiles().filter((n) => n !== MANIFEST_NAME) }, null, 2) + '\n';
  return {
    name: 'cascade-policies',
    configureServer(server) {
      server.middlewares.use('/policies/', (req, res, next) => {
        const fail = (status: number, message: string): void => {
          res.statusCode = status;
          res.setHeader('Content-Type', 'text/plain; charset=utf-8');
          res.end(message + '\n');
        };
        const raw = (req.url ?? '').split('?')[0].replace(/^\//, '');
        let name: string;
        try {
          name = decodeURIComponent(raw);
        } catch {
          // A malformed %-escape: say so in one line (it used to reach the client as a stack trace).
          fail(400, `bad request: /policies/${raw} is not a valid URL path (malformed %-escape)`);
          return;
        }
        if (name === MANIFEST_NAME) {
          res.setHeader('Content-Type', 'application/json');
          res.end(manifest());
          return;
        }
        if (!isServed(name) || !listFiles().includes(name)) {
          next();
          return;
        }
        let body: Buffer;
        try {
          body = readFileSync(join(dir, name));
        } catch (err) {
          fail(500, `policies/${name} cannot be read: ${(err as Error).message}`);
          return;
        }
        res.setHeader('Content-Type', contentType(name));
        res.setHeader('Content-Length', String(body.length));
        res.end(body);
      });
    },
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: `policies/${MANIFEST_NAME}`, source: manifest() });
      for (const name of listFiles()) {
        if (name === MANIFEST_NAME) continue;
        this.emitFile({
          type: 'asset',
          fileName: `policies/${name}`,
          source: readFileSync(join(dir, name)),
        });
      }
    },
  };
}

/**
 * The service worker (`dist/sw.js`, build only; src/ui/app/offline.ts registers it) is our own,
 * src/ui/app/sw.ts, given the precache list (injectManifest): both pages, the scripts and styles,
 * onnxruntime's wasm (about 15 MB, hence the size limit) and the policies with their manifest.json.
 * It refuses HTML or a failed response for any other file, and its install fails (the worker in
 * charge stays) unless every entry is valid; a new build's worker replaces the old one at once.
 */
function offlinePlugin(): Plugin[] {
  return VitePWA({
    strategies: 'injectManifest',
    srcDir: 'src/ui/app',
    filename: 'sw.ts',
    // src/ui/app/offline.ts registers it (no inline script: the pages' CSP allows none).
    injectRegister: false,
    devOptions: { enabled: false },
    manifest: {
      name: 'Cascade — physics juggling simulator',
      short_name: 'Cascade',
      description: 'Type a siteswap and watch a physics-simulated juggler perform it.',
      start_url: './',
      display: 'standalone',
      background_color: '#f4f1ea',
      theme_color: '#2f7fd1',
      icons: [{ src: 'favicon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' }],
    },
    injectManifest: {
      globPatterns: ['**/*.{html,js,css,svg,wasm,onnx,json}'],
      maximumFileSizeToCacheInBytes: 32 * 1024 * 1024,
      // A classic script: registered without `type: 'module'`, as the existing installs have it.
      rollupFormat: 'iife',
    },
  });
}

export default defineConfig({
  base: './',
  plugins: [policiesPlugin(resolve(import.meta.dirname, 'policies')), offlinePlugin()],
  // The page runs the wasm backend only (one thread); its build is a third the size of the default
  // WebGPU+wasm bundle. Node (CLI, tests) resolves onnxruntime-web itself and is not affected.
  resolve: { alias: [{ find: /^onnxruntime-web$/, replacement: 'onnxruntime-web/wasm' }] },
  // Named up front so the dev server need not discover them (and reload) on the first page view.
  // gifenc (the GIF worker's) and mediabunny (the video export's) are imported only on an export:
  // discovered then, they made the dev server re-optimise and reload the page, losing its state.
  optimizeDeps: {
    include: [
      'three',
      'three/examples/jsm/controls/OrbitControls.js',
      'planck',
      'gifenc',
      'mediabunny',
    ],
    exclude: ['onnxruntime-web'],
  },
  // ES module workers: the feasibility worker loads onnxruntime-web on demand (a split chunk).
  worker: { format: 'es' },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 2000,
    rolldownOptions: {
      input: {
        main: resolve(import.meta.dirname, 'index.html'),
        embed: resolve(import.meta.dirname, 'embed.html'),
      },
    },
  },
  server: {
    host: '127.0.0.1',
    port: 5173,
    // Transform the app's modules while the browser is still opening.
    warmup: { clientFiles: ['./src/ui/app/main.ts', './src/embed/embedPage.ts'] },
  },
  preview: { host: '127.0.0.1', port: 4173 },
});
