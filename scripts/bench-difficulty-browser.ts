// Browser benchmark of the app's difficulty check (src/ui/feasibility/difficultyPanel.ts): the whole report,
// margin and tempo map, in the page's Web Workers in headless Chromium, from the page's load to
// the finished report, N loads. Run after `npx vite build`; prints one JSON line per run and a
// summary with --json. The report's own `wallSeconds` starts when the workers are started.
import { openApp, openBrowser } from '../tests/browser/harness';

const USAGE = `npx tsx scripts/bench-difficulty-browser.ts [--pattern 5] [--runs 3]
  [--controller learned|reference] [--json]`;

function arg(name: string, fallback: string): string {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}

async function main(): Promise<number> {
  if (process.argv.includes('--help')) {
    process.stderr.write(USAGE + '\n');
    return 0;
  }
  const pattern = arg('pattern', '5');
  const runs = Number(arg('runs', '3'));
  const controller = arg('controller', 'learned');
  const json = process.argv.includes('--json');
  if (!(Number.isInteger(runs) && runs >= 1 && runs <= 20)) {
    process.stderr.write(`--runs must be a whole number from 1 to 20\n${USAGE}\n`);
    return 2;
  }
  const b = await openBrowser();
  const walls: number[] = [];
  try {
    for (let i = 0; i < runs; i++) {
      const page = await openApp(
        b,
        `?pattern=${encodeURIComponent(pattern)}&controller=${controller}`,
      );
      await page.waitForSelector('#f-assess[data-state="done"], #f-assess[data-state="failed"]', {
        state: 'attached',
        timeout: 300_000,
      });
      const r = await page.evaluate(() => {
        const d = (
          globalThis as unknown as {
            cascadeDebug: {
              difficulty(): {
                wallSeconds: number;
                simSeconds: number;
                controller: string;
                margin: { short: string } | null;
              } | null;
            };
          }
        ).cascadeDebug.difficulty();
        return {
          d,
          workers: navigator.hardwareConcurrency,
          state: document.querySelector('#f-assess')?.getAttribute('data-state'),
        };
      });
      await page.close();
      if (!r.d) throw new Error(`run ${i + 1}: the difficulty check ended ${r.state}`);
      walls.push(r.d.wallSeconds);
      const line = {
        run: i + 1,
        pattern,
        wallSeconds: r.d.wallSeconds,
        simSeconds: r.d.simSeconds,
        controller: r.d.controller,
        margin: r.d.margin?.short ?? null,
        hardwareConcurrency: r.workers,
      };
      if (json) process.stdout.write(JSON.stringify(line) + '\n');
      else
        process.stderr.write(
          `run ${i + 1}: ${line.wallSeconds.toFixed(2)} s (${line.simSeconds.toFixed(0)} s simulated, ${line.controller}, margin ${line.margin})\n`,
        );
    }
  } finally {
    await b.close();
  }
  const sorted = [...walls].sort((a, b) => a - b);
  const summary = {
    bench: {
      pattern,
      runs,
      medianWallSeconds: sorted[Math.floor((runs - 1) / 2)],
      minWallSeconds: sorted[0],
      maxWallSeconds: sorted[runs - 1],
    },
  };
  if (json) process.stdout.write(JSON.stringify(summary) + '\n');
  else process.stderr.write(`median ${summary.bench.medianWallSeconds.toFixed(2)} s\n`);
  return 0;
}

main().then(
  (code) => (process.exitCode = code),
  (e: unknown) => {
    process.stderr.write(
      `bench-difficulty-browser: ${e instanceof Error ? e.message : String(e)}\n`,
    );
    process.exitCode = 1;
  },
);
