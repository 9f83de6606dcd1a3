// A small, strict argument parser for the command-line programs (the CLI's commands, the env server,
// scripts): known flags only, typed values, clear errors. It imports nothing of ours.

export class UsageError extends Error {
  constructor(
    message: string,
    readonly usage = '',
  ) {
    super(message);
  }
}

export type FlagSpec = Record<
  string,
  {
    type: 'boolean' | 'number' | 'string';
    default?: unknown;
    help?: string;
    /** The flag no longer exists: passing it is a UsageError that says so and gives this hint. */
    removed?: string;
  }
>;

export interface ParsedArgs {
  flags: Record<string, boolean | number | string | undefined>;
  positional: string[];
}

/** Parses `--name value`, `--name=value` and boolean `--name`; unknown flags are a UsageError. */
export function parseArgs(argv: string[], spec: FlagSpec, usage: string): ParsedArgs {
  const flags: ParsedArgs['flags'] = {};
  for (const [name, s] of Object.entries(spec))
    flags[name] = s.default as ParsedArgs['flags'][string];
  const positional: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--') {
      positional.push(...argv.slice(i + 1));
      break;
    }
    if (!arg.startsWith('--') || arg === '--') {
      positional.push(arg);
      continue;
    }
    const eq = arg.indexOf('=');
    const name = arg.slice(2, eq === -1 ? undefined : eq);
    const s = spec[name];
    if (!s) throw new UsageError(`unknown option --${name}`, usage);
    if (s.removed !== undefined)
      throw new UsageError(`unknown option --${name} (removed: ${s.removed})`, usage);
    if (s.type === 'boolean') {
      if (eq !== -1) throw new UsageError(`--${name} takes no value`, usage);
      flags[name] = true;
      continue;
    }
    let value: string | undefined = eq === -1 ? argv[++i] : arg.slice(eq + 1);
    if (value === undefined) throw new UsageError(`--${name} needs a value`, usage);
    if (s.type === 'number') {
      const n = Number(value);
      if (value.trim() === '' || !Number.isFinite(n))
        throw new UsageError(`--${name} needs a number, got "${value}"`, usage);
      flags[name] = n;
    } else {
      flags[name] = value;
    }
    value = undefined;
  }
  return { flags, positional };
}
