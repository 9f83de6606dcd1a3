// The argument parser (src/args/args.ts): typed flags; unknown flags refused, removed ones with a hint.
import { describe, expect, it } from 'vitest';
import { parseArgs, UsageError } from '../../src/args/args';
import { run as juggle } from '../../src/cli/commands/juggle';

const spec = {
  n: { type: 'number', default: 1 },
  quiet: { type: 'boolean', default: false },
  old: { type: 'number', removed: 'nothing reads it any more' },
} as const;

describe('parseArgs', () => {
  it('reads typed flags and positionals', () => {
    const r = parseArgs(['a', '--n', '3', '--quiet', 'b'], spec, 'usage');
    expect(r.flags).toMatchObject({ n: 3, quiet: true });
    expect(r.positional).toEqual(['a', 'b']);
  });

  it('refuses an unknown flag', () => {
    expect(() => parseArgs(['--nope'], spec, 'usage')).toThrow(UsageError);
    expect(() => parseArgs(['--nope'], spec, 'usage')).toThrow('unknown option --nope');
  });

  it('refuses a removed flag, saying why', () => {
    expect(() => parseArgs(['--old', '2'], spec, 'usage')).toThrow(
      'unknown option --old (removed: nothing reads it any more)',
    );
  });

  it('juggle --seed is back (the seed of the execution noise) and checked', async () => {
    await expect(juggle(['3', '--seed', '1.5'])).rejects.toThrow(
      '--seed must be a whole number from 0 to 4294967295, got 1.5',
    );
  });
});
