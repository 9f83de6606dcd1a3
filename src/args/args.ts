// A small, strict argument parser for the command-line programs (the CLI's commands, the env server,
// scripts): known flags only, each given once, numbers decimal and inside their declared range,
// strings from their declared choices; every error names the flag. It imports nothing of ours.

export class UsageError extends Error {
  constructor(
    message: string,
    readonly usage = '',
    /** The flag the error is about, as typed (`--seed`); absent when it is about no one flag. */
    readonly flag?: string,
  ) {
    super(message);
  }
}

/** A number flag: decimal only, within [min, max]; `integer` ones refuse fractions and exponents. */
export interface NumberFlag {
  type: 'number';
  min: number;
  max: number;
  integer?: boolean;
  /** Said after the range in messages: "from 0.01 to 36000 s". */
  unit?: string;
  /** The range in the flag's own words, when the plain ones would hide a meaning ("0 (none)"). */
  words?: string;
  default?: number;
}

/** Comma-separated decimal numbers, each within [min, max], at most `maxCount` of them. */
export interface NumberListFlag {
  type: 'numbers';
  min: number;
  max: number;
  maxCount: number;
  unit?: string;
  default?: number[];
}

export interface StringFlag {
  type: 'string';
  /** When given, the only values accepted (the message lists them). */
  choices?: readonly string[];
  default?: string;
}

export interface BooleanFlag {
  type: 'boolean';
  default?: boolean;
}

/** The flag no longer exists: passing it is a UsageError that says so and gives this hint. */
export interface RemovedFlag {
  type: 'boolean' | 'number' | 'string';
  removed: string;
}

export type FlagDef = NumberFlag | NumberListFlag | StringFlag | BooleanFlag | RemovedFlag;
export type FlagSpec = Record<string, FlagDef>;

export type FlagValue = boolean | number | number[] | string | undefined;

export interface ParsedArgs {
  flags: Record<string, FlagValue>;
  positional: string[];
}

const INTEGER = /^[+-]?\d+$/;
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/**
 * `text` as a number when it is written in plain decimal ("12", "-0.5", "2.5e-3"; with `integer`
 * digits only), else null: no hex, octal or binary, no blanks, no Infinity or NaN.
 */
export function parseDecimal(text: string, integer = false): number | null {
  if (!(integer ? INTEGER : DECIMAL).test(text)) return null;
  const n = Number(text);
  if (!Number.isFinite(n) || (integer && !Number.isSafeInteger(n))) return null;
  return n;
}

/** "a whole number from 1 to 100000", "a number from 0.01 to 36000 s". */
export function rangeWords(def: NumberFlag | NumberListFlag): string {
  if (def.type === 'number' && def.words) return def.words;
  const what = def.type === 'number' && def.integer ? 'a whole number' : 'a number';
  return `${what} from ${def.min} to ${def.max}${def.unit ? ` ${def.unit}` : ''}`;
}

/** "a, b or c". */
function orList(xs: readonly string[]): string {
  return xs.length < 2 ? xs.join('') : `${xs.slice(0, -1).join(', ')} or ${xs[xs.length - 1]}`;
}

/** The value as the user typed it, quoted unless it reads as a plain number. */
function shown(text: string): string {
  return DECIMAL.test(text) ? text : `"${text}"`;
}

function numberValue(name: string, def: NumberFlag, text: string, usage: string): number {
  const n = parseDecimal(text, def.integer);
  if (n === null || n < def.min || n > def.max)
    throw new UsageError(
      `--${name} must be ${rangeWords(def)}, got ${shown(text)}`,
      usage,
      `--${name}`,
    );
  return n;
}

function listValue(name: string, def: NumberListFlag, text: string, usage: string): number[] {
  const items = text.split(',').map((s) => s.trim());
  const xs = items.map((s) => parseDecimal(s));
  const bad = xs.findIndex((x) => x === null || x < def.min || x > def.max);
  if (bad !== -1)
    throw new UsageError(
      `--${name} takes comma-separated numbers, each ${rangeWords(def).replace(/^a number /, '')}, e.g. ${def.min},${def.max}; got ${shown(items[bad])} in "${text}"`,
      usage,
      `--${name}`,
    );
  if (xs.length > def.maxCount)
    throw new UsageError(
      `--${name} takes at most ${def.maxCount} values, got ${xs.length}`,
      usage,
      `--${name}`,
    );
  return xs as number[];
}

/**
 * Parses `--name value`, `--name=value` and boolean `--name`. Unknown, removed and repeated flags,
 * a missing value, a number out of its range or not in decimal, and a string outside its choices
 * are a UsageError naming the flag. Defaults are taken as declared (they are ours, not checked).
 */
export function parseArgs(argv: string[], spec: FlagSpec, usage: string): ParsedArgs {
  const flags: ParsedArgs['flags'] = {};
  for (const [name, s] of Object.entries(spec))
    flags[name] = 'default' in s ? (s.default as FlagValue) : undefined;
  const seen = new Set<string>();
  const positional: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--') {
      positional.push(...argv.slice(i + 1));
      break;
    }
    if (!arg.startsWith('--')) {
      positional.push(arg);
      continue;
    }
    const eq = arg.indexOf('=');
    const name = arg.slice(2, eq === -1 ? undefined : eq);
    const flag = `--${name}`;
    const s = Object.hasOwn(spec, name) ? spec[name] : undefined;
    if (!s) throw new UsageError(`unknown option ${flag}`, usage, flag);
    if ('removed' in s)
      throw new UsageError(`unknown option ${flag} (removed: ${s.removed})`, usage, flag);
    if (seen.has(name)) throw new UsageError(`${flag} is given twice; give it once`, usage, flag);
    seen.add(name);
    if (s.type === 'boolean') {
      if (eq !== -1) throw new UsageError(`${flag} takes no value`, usage, flag);
      flags[name] = true;
      continue;
    }
    // A next argument that is itself an option is a forgotten value (`--policies --json`);
    // `--name=--x` passes such a value on purpose.
    const next = argv[i + 1];
    if (eq === -1 && (next === undefined || next.startsWith('--')))
      throw new UsageError(`${flag} needs a value`, usage, flag);
    const value = eq === -1 ? argv[++i] : arg.slice(eq + 1);
    if (s.type === 'number') flags[name] = numberValue(name, s, value, usage);
    else if (s.type === 'numbers') flags[name] = listValue(name, s, value, usage);
    else {
      if (s.choices && !s.choices.includes(value))
        throw new UsageError(`${flag} must be ${orList(s.choices)}, got "${value}"`, usage, flag);
      flags[name] = value;
    }
  }
  return { flags, positional };
}
