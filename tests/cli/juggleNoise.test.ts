// `juggle` juggles with the human execution noise unless told otherwise (issue 12): the default is
// scale 1, seed 0, said in the JSON and in words; `--noise 0` is the perfect machine, the very run
// the CLI made before the noise existed (its request had no noise options); sweeps and grids say
// in their summaries which noise they juggled with.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { run as juggle } from '../../src/cli/commands/juggle';
import { createReferencePolicies } from '../../src/control/reference';
import type { SessionOptions } from '../../src/control/session';
import { judgeJuggle, type JuggleReport } from '../../src/control/verdictRun';

let out: string[] = [];
let err: string[] = [];
beforeEach(() => {
  out = [];
  err = [];
  vi.spyOn(process.stdout, 'write').mockImplementation((s) => (out.push(String(s)), true));
  vi.spyOn(process.stderr, 'write').mockImplementation((s) => (err.push(String(s)), true));
});
afterEach(() => vi.restoreAllMocks());

/** The CLI's JSON lines for `args` (the reference controller, 3 s) and its exit status. */
async function cli(args: string[]): Promise<{ code: number; lines: Record<string, unknown>[] }> {
  const code = await juggle([...args, '--seconds', '3', '--controller', 'reference', '--json']);
  const lines = out.join('').trim().split('\n');
  out = [];
  return { code, lines: lines.map((l) => JSON.parse(l) as Record<string, unknown>) };
}

/** What `judgeJuggle` reports for 531 at these options, as the CLI would ask. */
function library(options: SessionOptions): Promise<JuggleReport> {
  return judgeJuggle({
    patterns: ['531'],
    eachS: 10,
    totalS: 3,
    options,
    policies: createReferencePolicies(),
    controller: 'reference',
    nowMs: () => performance.now(),
  });
}

/** A report without its wall-clock fields (the only ones that differ between equal runs). */
function juggled(r: object): object {
  const { wallSeconds: _w, realtimeFactor: _r, ...rest } = r as JuggleReport;
  return rest;
}

/** The CLI's request before the noise existed: timing, wind, wind aim; no noise options. */
const BEFORE_NOISE: SessionOptions = {
  handPeriodS: 0.5,
  dwellRatio: 0.7,
  windMps2: 0,
  aimIntoWind: true,
};

describe('juggle and the execution noise', () => {
  it('juggles with the human noise by default (scale 1, seed 0), as the library does when asked', async () => {
    const { code, lines } = await cli(['531']);
    expect(code).toBe(0);
    expect(lines[0]).toMatchObject({ noiseScale: 1, seed: 0 });
    const asked = await library({ ...BEFORE_NOISE, noiseScale: 1, seed: 0 });
    expect(juggled(lines[0])).toEqual(juggled(asked));
    // Another seed is another run.
    const other = await cli(['531', '--seed', '5']);
    expect(other.lines[0]).toMatchObject({ noiseScale: 1, seed: 5 });
    expect(other.lines[0].throwVelocityError).not.toEqual(lines[0].throwVelocityError);
  });

  it('--noise 0 is the perfect machine: the run of the CLI before the noise, field for field', async () => {
    const { code, lines } = await cli(['531', '--noise', '0']);
    expect(code).toBe(0);
    expect(lines[0]).toMatchObject({ noiseScale: 0, seed: 0 });
    const before = await library(BEFORE_NOISE);
    expect(juggled(lines[0])).toEqual(juggled(before));
    const human = await cli(['531']);
    expect(human.lines[0].throwVelocityError).not.toEqual(lines[0].throwVelocityError);
  });

  it('says the noise in words, and the help says the default', async () => {
    expect(await juggle(['531', '--seconds', '1', '--controller', 'reference'])).toBe(0);
    expect(out.join('')).toMatch(
      /^531: SUSTAINED \(reference controller; human noise ×1, seed 0\)\n/,
    );
    expect(err).toEqual([]); // the report is on stdout; stderr is for errors and progress
    out = [];
    await juggle(['531', '--seconds', '1', '--controller', 'reference', '--noise', '0.5']);
    expect(out.join('')).toMatch(/^531: \w+ \(reference controller; human noise ×0\.5, seed 0\)\n/);
    out = [];
    await juggle(['531', '--seconds', '1', '--controller', 'reference', '--noise', '0']);
    expect(out.join('')).toMatch(
      /^531: SUSTAINED \(reference controller; perfect machine, no execution noise\)\n/,
    );
    out = [];
    expect(await juggle(['--help'])).toBe(0);
    expect(out.join('')).toMatch(/--noise SCALE .*\n.*default 1 \(human\), 0 the perfect machine/);
  });

  it('a tempo grid and a sweep name the noise in their summaries', async () => {
    const grid = await cli(['3', '--grid-periods', '0.5', '--grid-dwells', '0.7', '--seed', '4']);
    expect(grid.lines[0]).toMatchObject({ noiseScale: 1, seed: 4 });
    expect(grid.lines[1].grid).toMatchObject({ cells: 1, noiseScale: 1, seed: 4 });
    const sweep = await cli(['--sweep-max-throw', '1', '--sweep-max-period', '1', '--noise', '0']);
    expect(sweep.lines.at(-1)!.sweep).toMatchObject({ patterns: 1, noiseScale: 0, seed: 0 });
    await juggle(
      ['--sweep-max-throw', '1', '--sweep-max-period', '1', '--seconds', '1'].concat([
        '--controller',
        'reference',
      ]),
    );
    expect(out.join('')).toMatch(/1 of 1 sustained 1 s \(100\.0 %; human noise ×1, seed 0\)\n/);
  });
});
