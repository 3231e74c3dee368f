// npm run build:lib: src/math as the ESM package packages/math (output in packages/math/dist, git-ignored).
// tsc emits the JavaScript and the declarations; the sources import each other without extensions
// (Vite and the tests resolve them), which plain Node refuses, so every relative specifier of the
// output is given the extension of the file it names. A specifier that names no file, or any bare
// import (a runtime dependency), fails the build.
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const pkg = join(root, 'packages/math');
const out = join(pkg, 'dist');

rmSync(out, { recursive: true, force: true });
execFileSync(
  process.execPath,
  [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(pkg, 'tsconfig.json')],
  { stdio: 'inherit' },
);

// import/export … from '…', import('…'), and import '…' (side-effect form)
const SPECIFIER = /(\bfrom\s*|\bimport\s*\(\s*|\bimport\s+)(['"])([^'"]+)\2/g;
let files = 0;
let rewritten = 0;
for (const name of readdirSync(out, { recursive: true })) {
  const file = join(out, String(name));
  if (!/\.(js|d\.ts)$/.test(file)) continue;
  files++;
  const text = readFileSync(file, 'utf8');
  const next = text.replace(SPECIFIER, (all, head, q, spec) => {
    if (!spec.startsWith('./') && !spec.startsWith('../')) {
      throw new Error(
        `build-lib: ${relative(root, file)} imports "${spec}": the package has no runtime dependencies`,
      );
    }
    if (/\.js$/.test(spec)) return all;
    const base = resolve(dirname(file), spec);
    const target = existsSync(`${base}.js`)
      ? `${spec}.js`
      : existsSync(join(base, 'index.js'))
        ? `${spec}/index.js`
        : null;
    if (!target)
      throw new Error(
        `build-lib: ${relative(root, file)} imports "${spec}", which names no file of the output`,
      );
    rewritten++;
    return `${head}${q}${target}${q}`;
  });
  if (next !== text) writeFileSync(file, next);
}
console.log(
  `build-lib: ${files} files in ${relative(root, out)}, ${rewritten} relative imports given their extension`,
);
