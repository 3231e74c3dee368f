import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';

const AXE = readFileSync('node_modules/axe-core/axe.min.js', 'utf8');

interface AxeResult {
  violations: { id: string; help: string; nodes: { target: string[] }[] }[];
}

/** axe-core on one slide (injected through the debugger, so the page's CSP stands). */
export async function axe(page: Page, id: string): Promise<string[]> {
  await page.evaluate(AXE);
  const result = await page.evaluate(
    (sel) =>
      (window as unknown as { axe: { run(c: unknown, o: unknown): Promise<AxeResult> } }).axe.run(
        { include: [[sel]] },
        { resultTypes: ['violations'] },
      ),
    `section[data-slide="${id}"]`,
  );
  return result.violations.map(
    (v) =>
      `${v.id}: ${v.help} at ${v.nodes
        .map((n) => n.target.join(' '))
        .slice(0, 3)
        .join(', ')}`,
  );
}
