// Lint rules for Cascade: the import direction of the layers and entry points (docs/design.md), and
// the core kept free of three.js, entry-point code and browser globals.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

/** Import patterns (gitignore style) for a folder of src/: the folder itself and what is inside. */
const folder = (name) => [`**/${name}`, `**/${name}/**`];

const THREE = { group: ['three', 'three/*'], message: 'The core must not import three.js.' };
const ENTRY_POINTS = {
  group: ['view', 'ui', 'embed', 'cli', 'server', 'args'].flatMap(folder),
  message: 'The core must not import entry points.',
};

/**
 * One block per core layer: what it may not import, beside three.js and the entry points. A flat
 * config's later block replaces an earlier one's `no-restricted-imports` for the same files, so
 * each layer lists all its patterns here, in one rule.
 */
const coreLayer = (layer, forbidden, message) => ({
  files: [`src/${layer}/**`],
  rules: {
    'no-restricted-imports': [
      'error',
      {
        patterns: [
          THREE,
          ENTRY_POINTS,
          ...(forbidden.length > 0 ? [{ group: forbidden.flatMap(folder), message }] : []),
        ],
      },
    ],
  },
});

const coreLayers = [
  coreLayer(
    'siteswap',
    ['sim', 'env', 'control'],
    'The notation (src/siteswap) imports nothing of ours.',
  ),
  coreLayer('sim', ['env', 'control'], 'The physics (src/sim) may import only src/siteswap.'),
  coreLayer('env', ['control'], 'The envs (src/env) may import only src/sim and src/siteswap.'),
  // control is the top of the core: the entry points are all it may not import.
  coreLayer('control', [], ''),
];

const coreGlobals = {
  files: ['src/siteswap/**', 'src/sim/**', 'src/env/**', 'src/control/**'],
  rules: {
    'no-restricted-globals': [
      'error',
      'window',
      'document',
      'navigator',
      'localStorage',
      'HTMLElement',
    ],
  },
};

/**
 * Between the Node entry points, imports go one way: the CLI may import the env server (its bench
 * runs it), the server never imports the CLI, and the argument parser both use (src/args)
 * imports nothing of ours.
 */
const nodeEntryPoints = [
  {
    files: ['src/server/**'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: folder('cli'),
              message: 'The env server must not import the CLI (docs/design.md).',
            },
          ],
        },
      ],
    },
  },
  {
    files: ['src/args/**'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: [
                'siteswap',
                'sim',
                'env',
                'control',
                'view',
                'ui',
                'embed',
                'cli',
                'server',
              ].flatMap(folder),
              message: 'The argument parser (src/args) imports nothing of ours.',
            },
          ],
        },
      ],
    },
  },
];

// The page's workers (src/ui/**/*Worker.ts) import only their own messages module and the core,
// so no DOM code of the page is bundled into a worker. Besides: the GIF worker its encoder
// (gifenc); the feasibility worker the juggler factory and the policy fetcher beside it, which
// themselves import only the core, the URL settings and the fetch with progress (checked below).
// A later block replaces an earlier one's rule for the same file, so each lists all it allows.
const CORE = String.raw`\.\./\.\./(?:siteswap|sim|env|control)(?:/.*)?`;
const onlyImports = (files, allowed, message) => ({
  files,
  rules: {
    'no-restricted-imports': [
      'error',
      { patterns: [{ regex: `^(?!(?:${allowed.join('|')})$)`, message }] },
    ],
  },
});
const WORKER_RULE =
  'A worker imports only its own messages module and the core (docs/app.md): whatever else it imports is bundled into the worker.';
const uiWorkers = [
  onlyImports(['src/ui/**/*Worker.ts'], [String.raw`\./[A-Za-z]+Messages`, CORE], WORKER_RULE),
  onlyImports(
    ['src/ui/export/gifWorker.ts'],
    [String.raw`\./gifMessages`, 'gifenc', CORE],
    WORKER_RULE,
  ),
  onlyImports(
    ['src/ui/runtime/feasibilityWorker.ts'],
    [
      String.raw`\./feasibilityMessages`,
      String.raw`\./jugglerFactory`,
      String.raw`\./policyLoader`,
      CORE,
    ],
    WORKER_RULE,
  ),
  onlyImports(
    ['src/ui/runtime/{jugglerFactory,policyLoader,fetchProgress,urlState}.ts'],
    [String.raw`\./(?:jugglerFactory|policyLoader|fetchProgress|urlState)`, CORE],
    'The feasibility worker loads this module: it imports only the core and the modules the worker may load.',
  ),
];

export default tseslint.config(
  {
    ignores: ['node_modules', 'dist', 'dist-lib', 'training', 'test-results', 'public', 'policies'],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    rules: {
      '@typescript-eslint/no-unused-vars': [
        'error',
        { argsIgnorePattern: '^_', varsIgnorePattern: '^_' },
      ],
    },
  },
  ...coreLayers,
  coreGlobals,
  ...nodeEntryPoints,
  ...uiWorkers,
);
