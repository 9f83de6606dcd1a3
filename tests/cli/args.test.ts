// The argument parser (src/args/args.ts): typed flags; unknown, removed and repeated flags refused;
// numbers decimal only and inside their declared range; strings from their declared choices.
import { describe, expect, it } from 'vitest';
import { parseArgs, parseDecimal, UsageError, type FlagSpec } from '../../src/args/args';
import { run as juggle } from '../../src/cli/commands/juggle';
import { NOISE_FLAGS, SESSION_FLAGS } from '../../src/cli/controllerArgs';
import { checkSessionOptions, defaultSessionOptions } from '../../src/control/index';

const spec = {
  n: { type: 'number', integer: true, min: 0, max: 10, default: 1 },
  x: { type: 'number', min: -1, max: 1, unit: 'm' },
  list: { type: 'numbers', min: 0.3, max: 1.2, maxCount: 3 },
  mode: { type: 'string', choices: ['fast', 'slow', 'exact'] },
  path: { type: 'string' },
  quiet: { type: 'boolean', default: false },
  old: { type: 'number', removed: 'nothing reads it any more' },
} as const satisfies FlagSpec;

function usageError(argv: string[]): UsageError {
  try {
    parseArgs(argv, spec, 'usage');
  } catch (e) {
    if (e instanceof UsageError) return e;
    throw e;
  }
  throw new Error(`parsed ${JSON.stringify(argv)} without complaint`);
}

describe('parseArgs', () => {
  it('reads typed flags and positionals', () => {
    const r = parseArgs(
      ['a', '--n', '3', '--quiet', 'b', '--x=-0.5', '--list', '0.3, 1.2', '--mode', 'slow'],
      spec,
      'usage',
    );
    expect(r.flags).toMatchObject({ n: 3, quiet: true, x: -0.5, list: [0.3, 1.2], mode: 'slow' });
    expect(r.positional).toEqual(['a', 'b']);
  });

  it('refuses an unknown flag', () => {
    expect(() => parseArgs(['--nope'], spec, 'usage')).toThrow(UsageError);
    expect(() => parseArgs(['--nope'], spec, 'usage')).toThrow('unknown option --nope');
    expect(usageError(['--toString', '1']).message).toBe('unknown option --toString');
  });

  it('refuses a removed flag, saying why', () => {
    expect(() => parseArgs(['--old', '2'], spec, 'usage')).toThrow(
      'unknown option --old (removed: nothing reads it any more)',
    );
  });

  it('refuses a flag given twice, naming it', () => {
    for (const argv of [
      ['--n', '1', '--n', '2'],
      ['--n=1', '--n', '1'],
      ['--quiet', '--quiet'],
      ['--path', 'a', '--path=b'],
    ]) {
      const e = usageError(argv);
      expect(e.flag).toBe(argv[0].split('=')[0]);
      expect(e.message).toBe(`${e.flag} is given twice; give it once`);
    }
  });

  it.each([
    [['--n', '0x10'], '--n must be a whole number from 0 to 10, got "0x10"'],
    [['--n', '0o7'], '--n must be a whole number from 0 to 10, got "0o7"'],
    [['--n', '0b1'], '--n must be a whole number from 0 to 10, got "0b1"'],
    [['--n', '1e1'], '--n must be a whole number from 0 to 10, got 1e1'],
    [['--n', '2.5'], '--n must be a whole number from 0 to 10, got 2.5'],
    [['--n', '11'], '--n must be a whole number from 0 to 10, got 11'],
    [['--n', '-1'], '--n must be a whole number from 0 to 10, got -1'],
    [['--n='], '--n must be a whole number from 0 to 10, got ""'],
    [['--n', ' 3'], '--n must be a whole number from 0 to 10, got " 3"'],
    [['--x', 'Infinity'], '--x must be a number from -1 to 1 m, got "Infinity"'],
    [['--x', 'NaN'], '--x must be a number from -1 to 1 m, got "NaN"'],
    [['--x', '1e30'], '--x must be a number from -1 to 1 m, got 1e30'],
    [['--x', '0x1'], '--x must be a number from -1 to 1 m, got "0x1"'],
    [['--n'], '--n needs a value'],
    [['--path', '--quiet'], '--path needs a value'],
    [['--quiet=yes'], '--quiet takes no value'],
    [['--mode', 'banana'], '--mode must be fast, slow or exact, got "banana"'],
    [
      ['--list', '0.5,0x1'],
      '--list takes comma-separated numbers, each from 0.3 to 1.2, e.g. 0.3,1.2; got "0x1" in "0.5,0x1"',
    ],
    [['--list', '0.5,,0.6'], /--list takes comma-separated numbers.*; got "" in "0.5,,0.6"/],
    [['--list', '0.5,2'], /--list takes comma-separated numbers, each from 0.3 to 1.2.*got 2 in/],
    [['--list', '0.5,0.5,0.5,0.5'], '--list takes at most 3 values, got 4'],
  ])('refuses %j: %s', (argv, message) => {
    const e = usageError(argv);
    expect(e.message).toMatch(message);
    expect(e.flag).toBe(argv[0].split('=')[0]);
  });

  it('takes a value that looks like an option when given with =', () => {
    expect(parseArgs(['--path=--odd'], spec, 'usage').flags.path).toBe('--odd');
  });

  it('reads plain decimals only', () => {
    expect(parseDecimal('12')).toBe(12);
    expect(parseDecimal('-0.5')).toBe(-0.5);
    expect(parseDecimal('.5')).toBe(0.5);
    expect(parseDecimal('2.5e-3')).toBe(0.0025);
    expect(parseDecimal('010', true)).toBe(10);
    for (const bad of ['', ' ', '0x10', '1e400', 'Infinity', '1_000', '1,5', '--1'])
      expect(parseDecimal(bad)).toBeNull();
    expect(parseDecimal('1e3', true)).toBeNull();
    expect(parseDecimal('9007199254740993', true)).toBeNull();
  });

  it('juggle --seed is back (the seed of the execution noise) and checked', async () => {
    await expect(juggle(['3', '--seed', '1.5'])).rejects.toThrow(
      '--seed must be a whole number from 0 to 4294967295, got 1.5',
    );
  });

  it('declares the session ranges that checkSessionOptions accepts, bound for bound', () => {
    const key = {
      period: 'handPeriodS',
      dwell: 'dwellRatio',
      wind: 'windMps2',
      noise: 'noiseScale',
      seed: 'seed',
    } as const;
    const flags = { ...SESSION_FLAGS, ...NOISE_FLAGS };
    for (const [name, f] of Object.entries(flags)) {
      const at = (v: number) =>
        checkSessionOptions({ ...defaultSessionOptions(), [key[name as keyof typeof key]]: v });
      const step = 'integer' in f ? 1 : 1e-9;
      expect(at(f.min), `${name} at ${f.min}`).toBeNull();
      expect(at(f.max), `${name} at ${f.max}`).toBeNull();
      expect(at(f.min - step), `${name} below ${f.min}`).not.toBeNull();
      expect(at(f.max + step), `${name} above ${f.max}`).not.toBeNull();
    }
  });
});
