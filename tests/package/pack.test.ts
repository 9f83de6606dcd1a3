// The installable package: `npm pack` (its prepack builds dist-lib/ and the declarations), the
// tarball installed into a scratch project, then the notation library used from plain Node, from
// TypeScript (nodenext and bundler resolution) and through a bundler, as a user of the package would.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { buildSync } from 'esbuild';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const TSC = join(ROOT, 'node_modules/typescript/bin/tsc');
const NPM = process.platform === 'win32' ? 'npm.cmd' : 'npm';

let work = '';
let app = '';
let packedFiles: string[] = [];

/** Runs a command, returning its status and both outputs (never throws on a non-zero exit). */
function run(cmd: string, args: string[], cwd: string) {
  const r = spawnSync(cmd, args, { cwd, encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 });
  if (r.error) throw r.error;
  return { status: r.status, out: `${r.stdout}${r.stderr}` };
}

/** Runs a command that must succeed; its output is shown when it does not. */
function ok(cmd: string, args: string[], cwd: string): string {
  const r = run(cmd, args, cwd);
  expect(r.status, `${cmd} ${args.join(' ')}\n${r.out}`).toBe(0);
  return r.out;
}

function tsconfig(resolution: 'nodenext' | 'bundler', file: string) {
  return JSON.stringify({
    compilerOptions: {
      strict: true,
      noEmit: true,
      skipLibCheck: false, // the package's own .d.ts files are checked, unresolved imports included
      target: 'ES2022',
      lib: ['ES2022', 'DOM'],
      types: [],
      module: resolution === 'nodenext' ? 'NodeNext' : 'ESNext',
      moduleResolution: resolution,
    },
    files: [file],
  });
}

beforeAll(() => {
  work = mkdtempSync(join(tmpdir(), 'cascade-pack-'));
  const stdout = execFileSync(NPM, ['pack', '--json', '--pack-destination', work], {
    cwd: ROOT,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
    maxBuffer: 64 * 1024 * 1024,
  });
  // The prepack build prints to stdout before npm's JSON report, which is the last array there.
  const report = stdout.startsWith('[\n') ? 0 : stdout.lastIndexOf('\n[\n') + 1;
  const packed = JSON.parse(stdout.slice(report)) as {
    filename: string;
    files: { path: string }[];
  }[];
  packedFiles = packed[0].files.map((f) => f.path);
  app = join(work, 'app');
  mkdirSync(app);
  writeFileSync(
    join(app, 'package.json'),
    JSON.stringify({ name: 'scratch', private: true, type: 'module' }),
  );
  ok(NPM, ['install', join(work, packed[0].filename), '--no-audit', '--no-fund'], app);
}, 240_000);

afterAll(() => {
  if (work) rmSync(work, { recursive: true, force: true });
});

describe('npm pack', () => {
  it('ships the built library, its declarations and the element, and nothing else', () => {
    for (const path of [
      'package.json',
      'LICENSE',
      'dist-lib/siteswap.js',
      'dist-lib/types/siteswap/index.d.ts',
      'dist-lib/cascade-juggler.js',
      'dist-lib/types/embed/cascadeJuggler.d.ts',
      'dist-lib/ort/ort-wasm-simd-threaded.wasm',
    ])
      expect(packedFiles).toContain(path);
    const outside = packedFiles.filter(
      (p) => !p.startsWith('dist-lib/') && !['package.json', 'README.md', 'LICENSE'].includes(p),
    );
    expect(outside).toEqual([]);
    expect(packedFiles.filter((p) => p.endsWith('.ts') && !p.endsWith('.d.ts'))).toEqual([]);
  });

  it('installs without dependencies of its own (the builds are bundled)', () => {
    const manifest = JSON.parse(
      readFileSync(join(app, 'node_modules/cascade-juggler/package.json'), 'utf8'),
    );
    expect(manifest.dependencies ?? {}).toEqual({});
  });
});

describe('the installed package', () => {
  it('imports in plain Node as an ES module', () => {
    const script = `
      import { parseSiteswap } from 'cascade-juggler/siteswap';
      const good = parseSiteswap('531');
      const bad = parseSiteswap('532');
      console.log(JSON.stringify({
        ok: good.ok, balls: good.value.balls, period: good.value.period, state: good.value.state,
        badOk: bad.ok, badCodes: bad.issues.map((i) => i.code),
      }));`;
    const out = ok(process.execPath, ['--input-type=module', '-e', script], app);
    expect(JSON.parse(out)).toEqual({
      ok: true,
      balls: 3,
      period: 3,
      state: '111',
      badOk: false,
      badCodes: expect.arrayContaining(['average-not-integer']),
    });
  });

  it.each(['nodenext', 'bundler'] as const)(
    'has declarations TypeScript resolves with %s resolution',
    (resolution) => {
      writeFileSync(
        join(app, 'good.ts'),
        `import { parseSiteswap, type Pattern } from 'cascade-juggler/siteswap';
import { CascadeJugglerElement } from 'cascade-juggler/element';
const r = parseSiteswap('531');
export const pattern: Pattern | null = r.ok ? r.value : null;
export const balls: number = r.ok ? r.value.balls : 0;
export const element: typeof HTMLElement = CascadeJugglerElement;
`,
      );
      // A misuse the declarations must catch: were the package typed `any`, this would compile.
      writeFileSync(
        join(app, 'bad.ts'),
        `import { parseSiteswap } from 'cascade-juggler/siteswap';
export const wrong: string = parseSiteswap('3').ok;
`,
      );
      writeFileSync(join(app, 'tsconfig.good.json'), tsconfig(resolution, 'good.ts'));
      writeFileSync(join(app, 'tsconfig.bad.json'), tsconfig(resolution, 'bad.ts'));
      ok(process.execPath, [TSC, '-p', 'tsconfig.good.json'], app);
      const bad = run(process.execPath, [TSC, '-p', 'tsconfig.bad.json'], app);
      expect(bad.status).not.toBe(0);
      expect(bad.out).toContain("bad.ts(2,14): error TS2322: Type 'boolean' is not assignable");
    },
  );

  it('resolves through a bundler (esbuild), for the library and the element', () => {
    writeFileSync(
      join(app, 'entry.js'),
      `import { parseSiteswap } from 'cascade-juggler/siteswap';\nconsole.log(parseSiteswap('(4,2x)*').value.balls);\n`,
    );
    // esbuild resolves from the scratch project, as a bundler in that project would.
    const bundle = (entry: string, outfile: string) =>
      buildSync({
        absWorkingDir: app,
        entryPoints: [entry],
        bundle: true,
        format: 'esm',
        outfile,
        logLevel: 'silent',
      });
    bundle('entry.js', 'out/entry.js');
    expect(ok(process.execPath, [join(app, 'out/entry.js')], app).trim()).toBe('3');

    writeFileSync(join(app, 'element.js'), `import 'cascade-juggler/element';\n`);
    bundle('element.js', 'out/element/element.js');
    expect(readFileSync(join(app, 'out/element/element.js'), 'utf8')).toContain(
      'customElements.define("cascade-juggler"',
    );
  });
});
