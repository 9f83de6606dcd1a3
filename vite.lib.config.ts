// Library build (`npm run build:lib` -> dist-lib/): the <cascade-juggler> custom element and the
// siteswap notation library as ES modules for docs sites and other programs. onnxruntime-web's wasm
// is copied to dist-lib/ort/ and loaded from there on demand (a library build would otherwise
// inline ~15 MB of wasm as base64 into a script).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { defaultClientConditions, defineConfig, type Plugin } from 'vite';

const ORT_DIST = resolve(import.meta.dirname, 'node_modules/onnxruntime-web/dist');
/** The single-thread wasm backend's two files (glue module + binary). */
const ORT_FILES = ['ort-wasm-simd-threaded.mjs', 'ort-wasm-simd-threaded.wasm'];

function copyOrtWasm(): Plugin {
  return {
    name: 'cascade-copy-ort-wasm',
    generateBundle() {
      for (const name of ORT_FILES)
        this.emitFile({
          type: 'asset',
          fileName: `ort/${name}`,
          source: readFileSync(resolve(ORT_DIST, name)),
        });
    },
  };
}

export default defineConfig({
  publicDir: false,
  // Emitted files (the margin's worker) are found relative to the script, wherever it is served.
  base: './',
  plugins: [copyOrtWasm()],
  // Read by src/ui/runtime/policyLoader.ts: where onnxruntime-web finds the files above, relative to the script.
  define: { __CASCADE_ORT_WASM_DIR__: JSON.stringify('./ort/') },
  resolve: {
    alias: [{ find: /^onnxruntime-web$/, replacement: 'onnxruntime-web/wasm' }],
    conditions: ['onnxruntime-web-use-extern-wasm', ...defaultClientConditions],
  },
  // ES module workers (the margin's worker loads onnxruntime-web on demand).
  worker: { format: 'es' },
  build: {
    outDir: 'dist-lib',
    emptyOutDir: true,
    chunkSizeWarningLimit: 2000,
    lib: {
      entry: {
        'cascade-juggler': resolve(import.meta.dirname, 'src/embed/cascadeJuggler.ts'),
        siteswap: resolve(import.meta.dirname, 'src/siteswap/index.ts'),
      },
      formats: ['es'],
    },
  },
});
