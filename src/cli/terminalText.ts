// What the command line writes is shown by a terminal, and part of it echoes the user's input
// (patterns, option values, paths): control characters in it must be shown, never obeyed (an ESC
// could recolour, retitle or rewrite the terminal). Human text is made visible character for
// character, so carets under an echoed pattern stay aligned; JSON lines escape them losslessly.

/**
 * C0 controls other than tab and newline, DEL, the C1 controls (U+0080-U+009F: 0x9B is a CSI on
 * its own in some terminals) and the bidirectional overrides and isolates (text that reads
 * differently from what it is).
 */
// eslint-disable-next-line no-control-regex -- finding control characters is the point
const UNSAFE = /[\u0000-\u0008\u000b-\u001f\u007f-\u009f\u202a-\u202e\u2066-\u2069]/g;

/** Control characters as one visible character each: C0 and DEL as their Control Pictures (␛). */
export function terminalSafe(text: string): string {
  return text.replace(UNSAFE, (c) => {
    const code = c.charCodeAt(0);
    if (code < 0x20) return String.fromCharCode(0x2400 + code);
    return code === 0x7f ? '\u2421' : '\ufffd';
  });
}

/** One JSON line in which every such character is a \u escape (JSON.stringify leaves C1 raw). */
export function jsonLine(value: unknown): string {
  return JSON.stringify(value).replace(
    UNSAFE,
    (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`,
  );
}

/** Writes one JSON object as one line on stdout (the --json contract). */
export function printJsonLine(value: unknown): void {
  process.stdout.write(jsonLine(value) + '\n');
}

/** Passes every string written to `stream` through terminalSafe (bytes go through untouched). */
export function guardTerminalOutput(stream: NodeJS.WriteStream): void {
  const write = stream.write.bind(stream) as (chunk: unknown, ...rest: unknown[]) => boolean;
  stream.write = ((chunk: unknown, ...rest: unknown[]) =>
    write(typeof chunk === 'string' ? terminalSafe(chunk) : chunk, ...rest)) as typeof stream.write;
}
