import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

// Layers import one way: deck -> slides -> scene -> math. The rules below make that a check.
const DOM_GLOBALS = ['window', 'document', 'navigator', 'location', 'localStorage', 'requestAnimationFrame', 'HTMLElement'];

export default tseslint.config(
  { ignores: ['dist/**', 'packages/math/dist/**', 'dist-perf/**', 'node_modules/**', 'test-results/**', 'playwright-report/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      '@typescript-eslint/no-non-null-assertion': 'off',
      'no-restricted-syntax': ['error', { selector: "CallExpression[callee.name='eval']", message: 'No eval: the CSP forbids it.' }],
    },
  },
  {
    files: ['src/math/**/*.ts'],
    languageOptions: { globals: { ...globals.es2022 } },
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['three', 'three/*'], message: 'src/math is pure: no three.js here.' },
            { group: ['**/scene/**', '**/slides/**', '**/deck/**', '../*/**'], message: 'src/math imports only src/math.' },
          ],
        },
      ],
      'no-restricted-globals': ['error', ...DOM_GLOBALS.map((name) => ({ name, message: 'src/math has no DOM.' }))],
    },
  },
  {
    files: ['src/scene/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ group: ['**/slides/**', '**/deck/**'], message: 'src/scene may import only math and three.' }] },
      ],
    },
  },
  {
    files: ['src/slides/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: [{ group: ['**/deck/**'], message: 'Slides may not import the deck.' }] }],
      'no-restricted-syntax': [
        'error',
        { selector: "CallExpression[callee.name='eval']", message: 'No eval: the CSP forbids it.' },
        {
          // reveal.js takes a slide holding a <section> for a vertical stack and turns its pointer events off
          selector: "CallExpression[arguments.0.value='section'][callee.name='el'], CallExpression[arguments.0.value='section'][callee.property.name='createElement']",
          message: 'No <section> inside a slide (reveal.js makes the slide a stack): a div, with role="region" and a label if it is one.',
        },
      ],
    },
  },
);
