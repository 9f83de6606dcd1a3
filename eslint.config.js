// Lint rules for Cascade; the core layers may not import three.js or entry-point code (docs/design.md).
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

const coreBoundary = {
  files: ['src/siteswap/**', 'src/sim/**', 'src/env/**', 'src/control/**'],
  rules: {
    'no-restricted-imports': [
      'error',
      {
        patterns: [
          { group: ['three', 'three/*'], message: 'The core must not import three.js.' },
          {
            group: ['**/view/**', '**/ui/**', '**/embed/**', '**/cli/**', '**/server/**'],
            message: 'The core must not import entry points.',
          },
        ],
      },
    ],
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
  coreBoundary,
);
