import js from '@eslint/js';
import { importX } from 'eslint-plugin-import-x';
import globals from 'globals';
import tseslint from 'typescript-eslint';

// Layers import one way: deck -> slides -> scene -> math. The rules below make that a check.
/** The deck's controllers that only deck.ts imports (src/deck/<name>/). */
const DECK_CONTROLLERS = ['embed', 'channel', 'study', 'speaker', 'print', 'probe'];
const DOM_GLOBALS = [
  'window',
  'document',
  'navigator',
  'location',
  'localStorage',
  'requestAnimationFrame',
  'HTMLElement',
];

export default tseslint.config(
  {
    ignores: [
      'dist/**',
      'packages/math/dist/**',
      'dist-perf/**',
      'node_modules/**',
      'test-results/**',
      'playwright-report/**',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      '@typescript-eslint/no-non-null-assertion': 'off',
      'no-restricted-syntax': [
        'error',
        { selector: "CallExpression[callee.name='eval']", message: 'No eval: the CSP forbids it.' },
      ],
    },
  },
  // src/math is pure: its top-level files and its topic folders may import only src/math.
  ...[
    ['src/math/*.ts', '../*'],
    ['src/math/*/*.ts', '../../*'],
  ].map(([files, outside]) => ({
    files: [files],
    languageOptions: { globals: { ...globals.es2022 } },
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['three', 'three/*'], message: 'src/math is pure: no three.js here.' },
            {
              group: ['**/scene/**', '**/slides/**', '**/deck/**', outside],
              message: 'src/math imports only src/math.',
            },
          ],
        },
      ],
      'no-restricted-globals': [
        'error',
        ...DOM_GLOBALS.map((name) => ({ name, message: 'src/math has no DOM.' })),
      ],
    },
  })),
  {
    files: ['src/scene/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['**/slides/**', '**/deck/**'], message: 'src/scene may import only math and three.' },
          ],
        },
      ],
    },
  },
  // src/i18n is below every layer: it imports nothing of src/ (and no DOM: the deck applies <html lang>).
  {
    files: ['src/i18n/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ group: ['../*', 'three', 'three/*'], message: 'src/i18n imports only src/i18n.' }] },
      ],
    },
  },
  // The deck's controllers: the base folders point one way (state <- url <- layout <- present), and
  // the controllers above them (embed, channel, study, speaker, print, probe) are wired by deck.ts
  // alone: none imports another.
  ...Object.entries({
    // the page's language: below everything of the deck (present, study and main.ts import it)
    lang: ['state', 'url', 'layout', 'present', ...DECK_CONTROLLERS],
    state: ['url', 'layout', 'present', ...DECK_CONTROLLERS],
    url: ['layout', 'present', ...DECK_CONTROLLERS],
    layout: ['present', ...DECK_CONTROLLERS],
    present: DECK_CONTROLLERS,
    ...Object.fromEntries(DECK_CONTROLLERS.map((c) => [c, DECK_CONTROLLERS.filter((o) => o !== c)])),
  }).map(([folder, above]) => ({
    files: [`src/deck/${folder}/**/*.ts`],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: above.map((f) => `../${f}/*`),
              message: `src/deck/${folder} may not import ${above.join(', ')}: deck.ts wires the controllers (docs/architecture.md).`,
            },
          ],
        },
      ],
    },
  })),
  // No import circles anywhere in src/: an interface file both sides import, the choice made by the caller.
  {
    files: ['src/**/*.ts'],
    plugins: { 'import-x': importX },
    settings: {
      'import-x/resolver': { node: { extensions: ['.ts', '.js'] } },
      'import-x/extensions': ['.ts'],
    },
    rules: { 'import-x/no-cycle': ['error', { ignoreExternal: true }] },
  },
  {
    files: ['src/slides/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ group: ['**/deck/**'], message: 'Slides may not import the deck.' }] },
      ],
      'no-restricted-syntax': [
        'error',
        { selector: "CallExpression[callee.name='eval']", message: 'No eval: the CSP forbids it.' },
        {
          // reveal.js takes a slide holding a <section> for a vertical stack and turns its pointer events off
          selector:
            "CallExpression[arguments.0.value='section'][callee.name='el'], CallExpression[arguments.0.value='section'][callee.property.name='createElement']",
          message:
            'No <section> inside a slide (reveal.js makes the slide a stack): a div, with role="region" and a label if it is one.',
        },
      ],
    },
  },
);
