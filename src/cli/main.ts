// CLI entry point: `npm run -s cli -- <command> ...`. Dispatches to src/cli/commands/<command>.ts.
// Contract (docs/design.md): --json prints one JSON object per line on stdout and nothing else
// there, an error object when there is no report; without it the report is on stdout; stderr holds
// errors and progress; bad arguments exit 2 with a usage message; no stack traces for user errors;
// a closed stdout (`| head`) ends quietly.
import { UsageError } from '../args/args';
import { asksForJson, errorObject } from './errorObject';
import { guardTerminalOutput, printJsonLine } from './terminalText';

interface CommandModule {
  run(argv: string[]): Promise<number>;
}

const COMMANDS: Record<string, { summary: string; load: () => Promise<CommandModule> }> = {
  siteswap: {
    summary: 'validate and describe patterns',
    load: () => import('./commands/siteswap'),
  },
  generate: {
    summary: 'list patterns for balls, max throw, period',
    load: () => import('./commands/generate'),
  },
  transition: {
    summary: 'throws from one pattern to another',
    load: () => import('./commands/transition'),
  },
  juggle: {
    summary: 'run the physics juggler headless and judge it',
    load: () => import('./commands/juggle'),
  },
  feasibility: {
    summary: 'robustness margin against execution noise, and the tempo map',
    load: () => import('./commands/feasibility'),
  },
  bench: { summary: 'speed benchmarks', load: () => import('./commands/bench') },
  spec: { summary: 'write or check policies/env-spec.json', load: () => import('./commands/spec') },
  evaluate: {
    summary: 'evaluate an exported ONNX policy on fresh episodes',
    load: () => import('./commands/evaluate'),
  },
};

function usage(): string {
  const lines = Object.entries(COMMANDS).map(([n, c]) => `  ${n.padEnd(11)} ${c.summary}`);
  return `usage: npm run -s cli -- <command> [options]\n\ncommands:\n${lines.join('\n')}\n\nRun a command with --help for its options.`;
}

/** Whether this run is in --json mode: then every way out prints one JSON object on stdout. */
const json = asksForJson(process.argv.slice(2));

async function main(argv: string[]): Promise<number> {
  const [name, ...rest] = argv;
  if (!name) {
    process.stderr.write(usage() + '\n');
    return 2;
  }
  if (name === '--help' || name === '-h') {
    process.stdout.write(usage() + '\n');
    return 0;
  }
  const command = Object.hasOwn(COMMANDS, name) ? COMMANDS[name] : undefined;
  if (!command) {
    const message = `unknown command "${name}"`;
    if (json) printJsonLine(errorObject('usage', message));
    process.stderr.write(`cascade: ${message}\n\n${usage()}\n`);
    return 2;
  }
  const mod = await command.load();
  try {
    return await mod.run(rest);
  } catch (err) {
    if (err instanceof UsageError) {
      if (json) printJsonLine(errorObject('usage', err.message, err.flag));
      process.stderr.write(
        `cascade ${name}: ${err.message}\n${err.usage ? '\n' + err.usage + '\n' : ''}`,
      );
      return 2;
    }
    throw err;
  }
}

// User input is echoed in messages: its control characters are shown, not obeyed (terminalText.ts).
guardTerminalOutput(process.stderr);
guardTerminalOutput(process.stdout);

// The reader of stdout went away (`cli generate ... | head -1`): nobody is left to tell, so stop
// at once and quietly, as a pipeline expects; any other write error is a bug.
process.stdout.on('error', (err: NodeJS.ErrnoException) => {
  if (err.code === 'EPIPE') process.exit(0);
  throw err;
});

main(process.argv.slice(2)).then(
  (code) => {
    process.exitCode = code;
  },
  (err: unknown) => {
    // A bug, not a user error: say so briefly; the stack goes to stderr only with CASCADE_DEBUG=1.
    const message = err instanceof Error ? err.message : String(err);
    if (json) printJsonLine(errorObject('internal', message));
    process.stderr.write(`cascade: internal error: ${message}\n`);
    if (process.env.CASCADE_DEBUG) process.stderr.write(`${(err as Error)?.stack ?? ''}\n`);
    process.exitCode = 3;
  },
);
