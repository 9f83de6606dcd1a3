// `cli juggle` from a separate process: the JSON contract, exit codes, and clear messages for an
// invalid pattern, for missing learned policies and for one that answers NaN while juggling (no
// stack traces). Kept to a few spawns.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseGridList } from '../../src/cli/commands/tempoGrid';
import { ACTION_SIZE } from '../../src/env/actions';
import { CATCH_OBS_SIZE, THROW_OBS_SIZE } from '../../src/env/observations';
import { fixtureMetadata, linearTanhModel, nanModel } from '../browser/onnxFixture';

function juggle(args: string[]) {
  const r = spawnSync('npx', ['tsx', 'src/cli/main.ts', 'juggle', ...args], {
    encoding: 'utf8',
    timeout: 60_000,
  });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

const CONTRACT_KEYS = [
  'patterns',
  'controller',
  'simSeconds',
  'drops',
  'firstDropAt',
  'catches',
  'throws',
  'throwVelocityError',
  'throwAimedError',
  'catchHeightError',
  'handoverDistance',
  'wallSeconds',
  'realtimeFactor',
  'verdict',
  'reasons',
];

describe('cli juggle', () => {
  it('prints one JSON object with the contract fields and exits 0 when sustained', () => {
    const r = juggle(['3', '--seconds', '3', '--controller', 'reference', '--json']);
    expect(r.code).toBe(0);
    const lines = r.stdout.trim().split('\n');
    expect(lines).toHaveLength(1);
    const j = JSON.parse(lines[0]);
    for (const k of CONTRACT_KEYS) expect(j).toHaveProperty(k);
    expect(j.noiseScale).toBe(1); // the human execution noise by default (docs/feasibility.md)
    expect(j.seed).toBe(0);
    expect(j.patterns).toEqual(['3']);
    expect(j.verdict).toBe('sustained');
    expect(j.simSeconds).toBeCloseTo(3, 5);
    expect(j.realtimeFactor).toBeGreaterThan(0);
  });

  it('reports invalid notation with where it is before looking for policies, exit 1, no stack trace', () => {
    const r = juggle(['5a', '--policies', 'no/such/dir']);
    expect(r.code).toBe(1);
    // The verdict is the report (stdout); the carets under the bad spans are errors (stderr).
    expect(r.stdout).toMatch(/^5a: INVALID/);
    expect(r.stdout).toMatch(/not valid siteswap: .*characters \d+-\d+/);
    expect(r.stderr).toMatch(/^ {2}5a\n {2}\^ +nothing lands on beat 0/);
    expect(r.stderr).not.toMatch(/\n\s+at /);
  });

  it('refuses a juggle shorter than one control step instead of calling it sustained', () => {
    const r = juggle(['531', '--seconds', '1e-300', '--controller', 'reference', '--json']);
    expect(r.code).toBe(2);
    // --json: one error object on stdout, the message for a person on stderr.
    expect(JSON.parse(r.stdout.trim())).toEqual({
      error: {
        code: 'usage',
        message: '--seconds must be a number from 0.01 to 36000 s, got 1e-300',
        flag: '--seconds',
      },
    });
    expect(r.stderr).toMatch(/--seconds must be a number from 0\.01 to 36000 s, got 1e-300/);
  });

  it('says clearly when there are no learned policies, exit 1', () => {
    const r = juggle(['3', '--policies', 'no/such/dir', '--json']);
    expect(r.code).toBe(1);
    const j = JSON.parse(r.stdout.trim());
    expect(j.verdict).toBe('no-policy');
    expect(j.reasons[0]).toMatch(/no learned catch policy: no\/such\/dir\/catch\.onnx is missing/);
    expect(r.stderr).toBe('');
  });

  it('finishes on the reference when a learned policy answers NaN, and says so (exit 1)', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-nan-policy-'));
    try {
      writeFileSync(join(dir, 'catch.onnx'), nanModel(CATCH_OBS_SIZE, ACTION_SIZE));
      writeFileSync(join(dir, 'throw.onnx'), linearTanhModel(THROW_OBS_SIZE, ACTION_SIZE, 2));
      for (const role of ['catch', 'throw'] as const)
        writeFileSync(join(dir, `${role}.json`), JSON.stringify(fixtureMetadata(role)));
      const r = juggle(['3', '--seconds', '1', '--policies', dir, '--json']);
      expect(r.code).toBe(1);
      const lines = r.stdout.trim().split('\n');
      expect(lines).toHaveLength(1);
      const j = JSON.parse(lines[0]);
      expect(j.simSeconds).toBeCloseTo(1, 5);
      expect(j.policyNotices).toEqual([
        expect.objectContaining({
          role: 'catch',
          policy: 'learned:catch',
          replacement: 'reference:catch',
          problem: expect.stringMatching(/^learned:catch: the model produced NaN for action 0$/),
        }),
      ]);
      expect(j.reasons).toContain(j.policyNotices[0].message);
      expect(r.stderr).not.toMatch(/internal error/);
      const human = juggle(['3', '--seconds', '0.5', '--policies', dir]);
      expect(human.code).toBe(1);
      expect(human.stdout).toMatch(
        /^3: \w+ \(learned controller; human noise ×1, seed 0; the reference controller took over the catch at \d+\.\d\d s\)\n/,
      );
      // A tempo grid does not count the cell as sustained by the learned policies.
      const grid = juggle(
        ['3', '--grid-periods', '0.5', '--grid-dwells', '0.7', '--seconds', '0.5'].concat([
          '--policies',
          dir,
          '--json',
        ]),
      );
      expect(grid.code).toBe(1);
      const summary = JSON.parse(grid.stdout.trim().split('\n').at(-1)!).grid;
      expect(summary).toMatchObject({ cells: 1, withinReach: 1, sustainedWithinReach: 0 });
      expect(summary.failures[0].reason).toMatch(/^The catch policy stopped working at /);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('runs a tempo grid: one line per cell, reach from the release speeds, a summary', () => {
    // The policies' tempo coverage, measured without execution noise.
    const r = juggle(
      ['3', 'e', '--grid-periods', '0.5', '--grid-dwells', '0.7', '--seconds', '2'].concat([
        '--controller',
        'reference',
        '--noise',
        '0',
        '--json',
      ]),
    );
    const lines = r.stdout
      .trim()
      .split('\n')
      .map((l) => JSON.parse(l));
    expect(lines).toHaveLength(3);
    expect(lines[0]).toMatchObject({ patterns: ['3'], withinReach: true, verdict: 'sustained' });
    // A 14 needs 15.5 m/s at a 0.5 s hand period: beyond the body's reach, so not counted.
    expect(lines[1]).toMatchObject({ patterns: ['e'], withinReach: false, handPeriodS: 0.5 });
    expect(lines[2].grid).toMatchObject({
      cells: 2,
      withinReach: 1,
      sustainedWithinReach: 1,
      noiseScale: 0,
    });
    expect(r.code).toBe(0);
    expect(parseGridList('0.35, 0.5,0.8')).toEqual([0.35, 0.5, 0.8]);
    expect(parseGridList('0.35,x')).toBeNull();
  });
});
