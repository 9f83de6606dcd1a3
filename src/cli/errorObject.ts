// The --json contract's error object (docs/design.md, "Command line"): a command that cannot give
// its report prints `{"error": {"code", "message", "flag"}}` as its one line on stdout in --json
// mode, so a reader always gets an object; the message goes to stderr too, for a person.
import { printJsonLine } from './terminalText';

/** usage: bad arguments (exit 2); no-policy, policy-refused, unreadable: exit 1; internal: 3. */
export type ErrorCode = 'usage' | 'no-policy' | 'policy-refused' | 'unreadable' | 'internal';

export interface ErrorObject {
  error: { code: ErrorCode; message: string; flag: string | null };
}

export function errorObject(code: ErrorCode, message: string, flag?: string): ErrorObject {
  return { error: { code, message, flag: flag ?? null } };
}

/** `cascade <command>: <message>` on stderr, and with `json` the error object on stdout. */
export function reportFailure(
  command: string,
  json: boolean,
  code: ErrorCode,
  message: string,
): void {
  process.stderr.write(`cascade ${command}: ${message}\n`);
  if (json) printJsonLine(errorObject(code, message));
}

/** Whether the arguments ask for --json (before any `--`), read before they are parsed. */
export function asksForJson(argv: string[]): boolean {
  const end = argv.indexOf('--');
  return (end === -1 ? argv : argv.slice(0, end)).includes('--json');
}
