import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

/**
 * The math as a package: `npm run build:lib` builds packages/math/dist, and plain Node (a child
 * process: no bundler, no DOM, no Vitest resolution) imports it by its package name through
 * `exports` and runs the README's three examples.
 */
const node = (args: string[]): string =>
  execFileSync(process.execPath, args, { cwd: 'packages/math', encoding: 'utf8' });

beforeAll(() => {
  execFileSync(process.execPath, ['scripts/build-lib.mjs'], { encoding: 'utf8' });
}, 120_000);

describe('keyframing-math, built', () => {
  it('has exports, declarations and no runtime dependencies', () => {
    const pkg = JSON.parse(readFileSync('packages/math/package.json', 'utf8')) as Record<string, unknown>;
    expect(pkg.type).toBe('module');
    expect(pkg.exports).toMatchObject({ '.': { types: './dist/index.d.ts', default: './dist/index.js' } });
    expect(pkg.dependencies).toBeUndefined();
    expect(readFileSync('packages/math/dist/index.d.ts', 'utf8')).toMatch(
      /export \* from '\.\/curves\/curves\.js'/,
    );
  });

  it('loads in plain Node by its name, and every name the README lists exists', () => {
    const readme = readFileSync('packages/math/README.md', 'utf8');
    const table = readme.slice(readme.indexOf('## API'), readme.indexOf('## Examples'));
    const names = [...new Set([...table.matchAll(/`([A-Za-z_][A-Za-z0-9_]*)/g)].map((m) => m[1]!))].filter(
      (n) => !['dist', 'motion'].includes(n),
    );
    const missing = node([
      '--input-type=module',
      '-e',
      `const m = await import('keyframing-math'); console.log(JSON.stringify(${JSON.stringify(names)}.filter((n) => !(n in m))));`,
    ]);
    expect(names.length).toBeGreaterThan(50);
    expect(JSON.parse(missing)).toEqual([]);
  });

  it('runs the three examples', () => {
    const speed = node(['examples/constant-speed.mjs']);
    expect(speed).toContain('length 4.755436, 8 frames of 0.594430');
    expect(speed).toContain('arc per frame from 0.594430 to 0.594430');
    const ease = node(['examples/parabolic-ease.mjs']);
    expect(ease).toContain('v0 1.2500, A 6.2500, D 6.2500');
    expect(ease).toContain('t 0.5: s 0.5000');
    const table = node(['examples/arc-length-table.mjs']);
    expect(table).toContain('table length 5.2577, precise 5.2684');
    expect(table).toContain('s = L/2 at u 0.5000');
  });

  it('the README shows the examples as they are', () => {
    const readme = readFileSync('packages/math/README.md', 'utf8');
    for (const f of ['constant-speed', 'parabolic-ease', 'arc-length-table']) {
      const src = readFileSync(`packages/math/examples/${f}.mjs`, 'utf8');
      const firstImport = src.split('\n').find((l) => l.startsWith('import '))!;
      expect(readme).toContain(firstImport);
    }
  });
});
