// `spec [--check] [--out PATH]`: writes policies/env-spec.json from the env code, or checks that
// the committed file is current (exit 1 with what differs when it is stale). A path that cannot be
// read or written is one line with the OS's reason, exit 1.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { parseArgs, UsageError } from '../../args/args';
import { printJsonLine } from '../terminalText';
import { currentEnvSpec, envSpecText } from '../../env/spec';

const USAGE = `usage: npm run -s cli -- spec [--check] [--out PATH] [--json]
  writes the env spec (observation/action names and bounds, dt, versions, hash) generated from
  src/env to policies/env-spec.json; --check only compares and exits 1 when the file is stale.`;

export async function run(argv: string[]): Promise<number> {
  const { flags, positional } = parseArgs(
    argv,
    {
      check: { type: 'boolean', default: false },
      out: { type: 'string', default: 'policies/env-spec.json' },
      json: { type: 'boolean', default: false },
      help: { type: 'boolean', default: false },
    },
    USAGE,
  );
  if (flags.help) {
    process.stdout.write(USAGE + '\n');
    return 0;
  }
  if (positional.length > 0)
    throw new UsageError(`unexpected argument ${JSON.stringify(positional[0])}`, USAGE);
  const path = String(flags.out);
  const spec = currentEnvSpec();
  const text = envSpecText(spec);
  // A failure (missing, stale, unreadable, unwritable) is an error; success is the report.
  const say = (line: string, obj: { ok: boolean } & Record<string, unknown>) => {
    if (flags.json) printJsonLine(obj);
    else (obj.ok ? process.stdout : process.stderr).write(line + '\n');
  };
  if (flags.check) {
    if (!existsSync(path)) {
      say(`${path} is missing: run \`npm run -s cli -- spec\` and commit it`, {
        ok: false,
        path,
        reason: 'missing',
        sha256: spec.sha256,
      });
      return 1;
    }
    let committed: string;
    try {
      committed = readFileSync(path, 'utf8');
    } catch (err) {
      say(`cascade spec: cannot read ${path}: ${(err as Error).message}`, {
        ok: false,
        path,
        reason: 'unreadable',
        error: (err as Error).message,
        sha256: spec.sha256,
      });
      return 1;
    }
    if (committed === text) {
      say(`${path} is current (sha256 ${spec.sha256})`, { ok: true, path, sha256: spec.sha256 });
      return 0;
    }
    let committedHash = 'unreadable';
    try {
      committedHash = String((JSON.parse(committed) as { sha256?: unknown }).sha256 ?? 'none');
    } catch {
      committedHash = 'not valid JSON';
    }
    say(
      `${path} is stale: it has sha256 ${committedHash}, the code gives ${spec.sha256}. ` +
        'Run `npm run -s cli -- spec` and commit the file (and retrain or re-export policies ' +
        'whose metadata records the old hash).',
      { ok: false, path, reason: 'stale', committed: committedHash, sha256: spec.sha256 },
    );
    return 1;
  }
  try {
    writeFileSync(path, text);
  } catch (err) {
    say(`cascade spec: cannot write ${path}: ${(err as Error).message}`, {
      ok: false,
      path,
      reason: 'unwritable',
      error: (err as Error).message,
      sha256: spec.sha256,
    });
    return 1;
  }
  say(`wrote ${path} (sha256 ${spec.sha256})`, { ok: true, path, sha256: spec.sha256 });
  return 0;
}
