// The env server's launcher (`npm run -s env-server -- ARGS`, and what the TypeScript and Python
// clients spawn): bundles src/server/envServer.ts with esbuild, then runs the bundle
// in this process. Bundled, every call between our modules is a plain call (tsx's per-module
// transform routes each imported name through a getter), which makes the env step measurably
// cheaper (docs/experiments/2026-12-13-results-archive.md, "Env server, third session"). The bundle is built from the TypeScript source at every
// start (~0.2 s), so it cannot go stale; it is written under node_modules/.cache, one folder per
// content hash, by rename, so servers starting side by side never see a half-written file; bundles
// of other versions are removed after a day.
import { build } from 'esbuild';
import { createHash } from 'node:crypto';
import {
  existsSync,
  mkdirSync,
  readdirSync,
  renameSync,
  rmSync,
  statSync,
  utimesSync,
  writeFileSync,
} from 'node:fs';
import { dirname, join } from 'node:path';
import process from 'node:process';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = dirname(dirname(fileURLToPath(import.meta.url)));
const cacheRoot = join(root, 'node_modules', '.cache', 'cascade-env-server');

async function bundle() {
  const result = await build({
    entryPoints: { envServer: join(root, 'src/server/envServer.ts') },
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    outdir: 'out',
    outExtension: { '.js': '.mjs' },
    write: false,
    logLevel: 'silent',
  });
  const hash = createHash('sha256');
  for (const f of result.outputFiles) hash.update(f.path).update(f.contents);
  const dir = join(cacheRoot, hash.digest('hex').slice(0, 16));
  if (!existsSync(join(dir, 'envServer.mjs'))) {
    const tmp = `${dir}.tmp-${process.pid}`;
    mkdirSync(tmp, { recursive: true });
    for (const f of result.outputFiles)
      writeFileSync(join(tmp, f.path.split(/[\\/]/).pop()), f.contents);
    try {
      renameSync(tmp, dir);
    } catch {
      // Another server renamed the same content first: use its folder.
      rmSync(tmp, { recursive: true, force: true });
    }
  } else utimesSync(dir, new Date(), new Date()); // in use: not "unused for a day"
  pruneOld(dir);
  return join(dir, 'envServer.mjs');
}

/** Removes bundles of other code versions unused for a day (one is written per source change). */
function pruneOld(keep) {
  const dayMs = 24 * 3600 * 1000;
  for (const name of readdirSync(cacheRoot)) {
    const path = join(cacheRoot, name);
    try {
      if (path !== keep && Date.now() - statSync(path).mtimeMs > dayMs)
        rmSync(path, { recursive: true, force: true });
    } catch {
      // Gone already, or in use elsewhere: leave it.
    }
  }
}

let entry;
try {
  entry = await bundle();
} catch (err) {
  const detail = err?.errors?.[0]?.text ?? err?.message ?? String(err);
  process.stderr.write(`env-server: cannot bundle src/server/envServer.ts: ${detail}\n`);
  process.exit(3);
}
await import(pathToFileURL(entry).href);
