// Checks of an env config's top-level keys: a misspelled key must be refused with its name, not
// silently ignored (the env server passes the trainer's --config straight to the envs).

/** Messages for keys of `config` that are not in `known`; empty when all are. */
export function configKeyProblems(config: object, known: readonly string[]): string[] {
  return Object.keys(config)
    .filter((k) => !known.includes(k))
    .map((k) => `"${k}" is not an env config key (known: ${known.join(', ')})`);
}
