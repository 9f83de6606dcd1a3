// Commands refuse what cannot work before doing anything (issue 34): every bad number, repeated
// flag or unknown choice is a usage error naming the flag and its range, and in --json mode the
// one line on stdout is an error object (docs/design.md, "Command line"), an empty listing too.
import { spawnSync } from 'node:child_process';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { UsageError } from '../../src/args/args';
import { run as bench } from '../../src/cli/commands/bench';
import { run as evaluate } from '../../src/cli/commands/evaluate';
import { run as feasibility } from '../../src/cli/commands/feasibility';
import { run as generate } from '../../src/cli/commands/generate';
import { run as juggle } from '../../src/cli/commands/juggle';
import { run as siteswap } from '../../src/cli/commands/siteswap';
import { run as spec } from '../../src/cli/commands/spec';
import { run as transition } from '../../src/cli/commands/transition';

const ROOT = new URL('../..', import.meta.url).pathname;
const COMMANDS = { bench, evaluate, feasibility, generate, juggle, siteswap, spec, transition };
const GEN = ['--balls', '3', '--max', '5', '--period', '3'];

function capture() {
  const out: string[] = [];
  const err: string[] = [];
  vi.spyOn(process.stdout, 'write').mockImplementation((s) => (out.push(String(s)), true));
  vi.spyOn(process.stderr, 'write').mockImplementation((s) => (err.push(String(s)), true));
  return { out, err };
}

afterEach(() => vi.restoreAllMocks());

function cli(...args: string[]) {
  const r = spawnSync('npx', ['tsx', 'src/cli/main.ts', ...args], { encoding: 'utf8', cwd: ROOT });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('bad arguments are refused before anything runs, naming the flag and its range', () => {
  it.each([
    [
      'juggle',
      ['3', '--seconds', '0x10'],
      '--seconds',
      'a number from 0.01 to 36000 s, got "0x10"',
    ],
    ['juggle', ['3', '--seed', '1e30'], '--seed', 'a whole number from 0 to 4294967295, got 1e30'],
    ['juggle', ['3', '--seed', '4294967296'], '--seed', 'from 0 to 4294967295, got 4294967296'],
    ['juggle', ['3', '--each', '0o7'], '--each', 'a number from 0.01 to 36000 s, got "0o7"'],
    ['juggle', ['3', '--period', '0b1'], '--period', 'a number from 0.3 to 1.2 s, got "0b1"'],
    ['juggle', ['3', '--dwell', '1'], '--dwell', 'a number from 0.3 to 0.9, got 1'],
    ['juggle', ['3', '--wind', ''], '--wind', 'a number from -20 to 20 m/s², got ""'],
    ['juggle', ['3', '--noise', 'Infinity'], '--noise', 'from 0 (none) to 10 (1 = the human'],
    [
      'juggle',
      ['3', '--controller', 'banana'],
      '--controller',
      'learned or reference, got "banana"',
    ],
    ['juggle', ['3', '--seed', '1', '--seed', '2'], '--seed', 'is given twice'],
    ['juggle', ['3', '--json', '--json'], '--json', 'is given twice'],
    ['juggle', ['3', '--policies', '--json'], '--policies', 'needs a value'],
    ['juggle', ['3', '--grid-periods', '0.5,0x1'], '--grid-periods', 'each from 0.3 to 1.2 s'],
    ['juggle', ['--sweep-max-throw', '1e1'], '--sweep-max-throw', 'a whole number from 1 to 15'],
    ['juggle', ['--sweep-every', '2'], '--sweep-every', 'samples a sweep: give --sweep-max-throw'],
    [
      'juggle',
      ['--sweep-max-throw', '3', '--sweep-every', '3', '--sweep-offset', '3'],
      '--sweep-offset',
      'from 0 to --sweep-every - 1 (2), got 3',
    ],
    ['juggle', ['3', '4', '--each', '20000'], '--each', 'patterns must be at most 36000 s'],
    ['bench', ['--controller', 'banana'], '--controller', 'learned or reference, got "banana"'],
    ['bench', ['--quick', '--quick'], '--quick', 'is given twice'],
    [
      'evaluate',
      ['catch', '--episodes', '1e9'],
      '--episodes',
      'a whole number from 1 to 100000, got 1e9',
    ],
    ['evaluate', ['catch', '--episodes', '100001'], '--episodes', 'from 1 to 100000, got 100001'],
    ['evaluate', ['catch', '--seed', '1e30'], '--seed', 'a whole number from 0 to 4294967295'],
    ['evaluate', ['catch', '--batch', '0'], '--batch', 'a whole number from 1 to 1000, got 0'],
    ['evaluate', ['catch', '--controller', 'banana'], '--controller', 'learned or reference'],
    [
      'generate',
      ['--balls', '0x3', '--max', '5', '--period', '3'],
      '--balls',
      'a whole number from 0 to 35, got "0x3"',
    ],
    [
      'generate',
      [...GEN, '--limit', '1e3'],
      '--limit',
      'a whole number from 0 to 1000000000, got 1e3',
    ],
    ['generate', [...GEN, '--budget-s', '0'], '--budget-s', 'a number from 0.01 to 86400 s, got 0'],
    ['generate', [...GEN, '--period', '4'], '--period', 'is given twice'],
    ['generate', ['--balls', '3', '--max', '5'], '--period', 'is required'],
    ['siteswap', ['--max-length', '1.5', '3'], '--max-length', 'a whole number from 1 to 1000000'],
    [
      'transition',
      ['3', '51', '--max-throw', '36'],
      '--max-throw',
      'a whole number from 1 to 35, got 36',
    ],
    ['feasibility', ['3', '--seeds', '33'], '--seeds', 'a whole number from 1 to 32, got 33'],
    ['feasibility', ['3', '--max-noise', '50'], '--max-noise', 'a number from 1 to 10, got 50'],
    ['feasibility', ['3', '--cell-seconds', '0x5'], '--cell-seconds', 'a number from 0.5 to 600 s'],
    ['feasibility', ['3', '--bench', '1.5'], '--bench', 'a whole number from 1 to 20, got 1.5'],
    ['feasibility', ['3', '--grid-dwells', '0.2'], '--grid-dwells', 'each from 0.3 to 0.9'],
    ['spec', ['--check', '--check'], '--check', 'is given twice'],
  ] as const)('%s %j: %s %s', async (name, argv, flag, words) => {
    const c = capture();
    const command = COMMANDS[name];
    const e = await command([...argv]).then(
      () => null,
      (err: unknown) => err,
    );
    expect(e).toBeInstanceOf(UsageError);
    expect((e as UsageError).flag).toBe(flag);
    expect((e as UsageError).message).toMatch(new RegExp(`^${flag.replace(/-/g, '\\-')} `));
    expect((e as UsageError).message).toContain(words);
    expect(c.out).toEqual([]); // nothing ran, nothing printed
  });
});

describe('--json: always exactly one JSON object on stdout', () => {
  it('a usage error is an error object on stdout, the message on stderr, exit 2', () => {
    for (const args of [
      ['juggle', '3', '--seconds', '0x10', '--json'],
      ['bench', '--controller', 'banana', '--json'],
    ]) {
      const r = cli(...args);
      expect(r.code).toBe(2);
      const lines = r.stdout.split('\n').filter(Boolean);
      expect(lines).toHaveLength(1);
      const flag = args[args.length - 3];
      expect(JSON.parse(lines[0])).toEqual({
        error: { code: 'usage', message: expect.stringMatching(`^${flag} must be `), flag },
      });
      expect(r.stderr).toContain(JSON.parse(lines[0]).error.message);
    }
  }, 60_000);

  it('an unknown command too, with no flag', () => {
    const r = cli('banana', '--json');
    expect(r.code).toBe(2);
    expect(JSON.parse(r.stdout)).toEqual({
      error: { code: 'usage', message: 'unknown command "banana"', flag: null },
    });
  }, 60_000);

  it('generate with nothing to list prints one object saying so, exit 0', async () => {
    const c = capture();
    expect(await generate(['--balls', '5', '--max', '3', '--period', '3', '--json'])).toBe(0);
    expect(c.out).toHaveLength(1);
    expect(JSON.parse(c.out[0])).toEqual({
      empty: {
        balls: 5,
        maxThrow: 3,
        period: 3,
        filter: 'all',
        stoppedAfterS: null,
        message: expect.stringMatching(
          /^no patterns with 5 balls.*: throws up to 3 cannot keep 5 balls up/,
        ),
      },
    });
    c.out.length = 0;
    expect(await generate([...GEN, '--limit', '0', '--excited', '--json'])).toBe(0);
    expect(JSON.parse(c.out.join(''))).toMatchObject({
      empty: { filter: 'excited', message: expect.stringMatching(/--limit 0 lists none$/) },
    });
  });
});
