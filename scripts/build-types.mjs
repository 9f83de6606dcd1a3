// Type declarations for the package (`npm run build:lib`, after the Vite library build): emits
// tsconfig.types.json's declarations in memory, keeps only the files its two entries reach, and
// writes them to dist-lib/types/ with `.js`/`/index.js` on every relative specifier, as Node's
// ESM resolution (TypeScript's `nodenext`) requires; `bundler` resolution reads them as well.
import console from 'node:console';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import process from 'node:process';
import ts from 'typescript';

const ROOT = resolve(import.meta.dirname, '..');
const CONFIG = join(ROOT, 'tsconfig.types.json');

function fail(lines) {
  for (const line of lines) console.error(`build-types: ${line}`);
  process.exit(1);
}

const host = { ...ts.sys, onUnRecoverableConfigFileDiagnostic: (d) => fail([message(d)]) };
const config = ts.getParsedCommandLineOfConfigFile(CONFIG, {}, host);
if (config.errors.length > 0) fail(config.errors.map(message));
const outDir = config.options.outDir;
if (!outDir) fail(['tsconfig.types.json must set outDir']);

const emitted = new Map(); // absolute .d.ts path -> text
const program = ts.createProgram(config.fileNames, config.options);
const result = program.emit(
  undefined,
  (file, text) => emitted.set(resolve(file), text),
  undefined,
  true,
);
const problems = [...ts.getPreEmitDiagnostics(program), ...result.diagnostics];
if (problems.length > 0) fail(problems.map(message));

/** The declaration file emitted for a source file. */
function declarationOf(sourceFile) {
  const rel = relative(config.options.rootDir, sourceFile).replace(/\.tsx?$/, '.d.ts');
  return resolve(outDir, rel);
}

/** A relative specifier written as Node's ESM resolution needs it, and the file it names. */
function resolveSpecifier(fromFile, specifier) {
  const base = resolve(dirname(fromFile), specifier);
  if (emitted.has(`${base}.d.ts`)) return { file: `${base}.d.ts`, written: `${specifier}.js` };
  if (emitted.has(join(base, 'index.d.ts')))
    return { file: join(base, 'index.d.ts'), written: `${specifier}/index.js` };
  return null;
}

const keep = new Map(); // absolute .d.ts path -> rewritten text
const queue = config.fileNames.map((f) => declarationOf(resolve(f)));
while (queue.length > 0) {
  const file = queue.pop();
  if (keep.has(file)) continue;
  const text = emitted.get(file);
  if (text === undefined) fail([`no declaration was emitted for ${relative(ROOT, file)}`]);
  let out = '';
  let at = 0;
  for (const literal of moduleSpecifiers(file, text)) {
    const spec = literal.text;
    if (!spec.startsWith('.'))
      fail([
        `${relative(ROOT, file)} refers to the package "${spec}": the published types must stand alone`,
      ]);
    const target = resolveSpecifier(file, spec);
    if (target === null)
      fail([`${relative(ROOT, file)}: cannot find the declaration of "${spec}"`]);
    // Replace what lies between the quotes, keeping the file's own quote marks.
    out += text.slice(at, literal.getStart() + 1) + target.written;
    at = literal.getEnd() - 1;
    queue.push(target.file);
  }
  keep.set(file, out + text.slice(at));
}

rmSync(outDir, { recursive: true, force: true });
for (const [file, text] of keep) {
  mkdirSync(dirname(file), { recursive: true });
  writeFileSync(file, text);
}
console.log(`build-types: ${keep.size} declaration files in ${relative(ROOT, outDir)}/`);

/** Every module specifier in a declaration file (import/export ... from, import('...') types), in order. */
function moduleSpecifiers(fileName, text) {
  const found = [];
  const visit = (node) => {
    if ((ts.isImportDeclaration(node) || ts.isExportDeclaration(node)) && node.moduleSpecifier)
      found.push(node.moduleSpecifier);
    else if (ts.isImportTypeNode(node) && ts.isLiteralTypeNode(node.argument))
      found.push(node.argument.literal);
    else if (ts.isExternalModuleReference(node)) found.push(node.expression);
    ts.forEachChild(node, visit);
  };
  visit(ts.createSourceFile(fileName, text, ts.ScriptTarget.Latest, true));
  return found.filter(ts.isStringLiteral).sort((a, b) => a.getStart() - b.getStart());
}

function message(d) {
  const text = ts.flattenDiagnosticMessageText(d.messageText, '\n');
  if (!d.file || d.start === undefined) return text;
  const { line, character } = d.file.getLineAndCharacterOfPosition(d.start);
  return `${relative(ROOT, d.file.fileName)}:${line + 1}:${character + 1}: ${text}`;
}
