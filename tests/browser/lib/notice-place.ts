import type { Frame, Page } from '@playwright/test';

/**
 * Where the "No slide named …" notice (deck/url/unknown-slide.ts) sits, as read in the page: what it
 * covers and how large its link and its dismiss button are. `content` is the first thing it must
 * not cover (the slide on screen, or the study view's section after it). Returns what is wrong.
 */
export async function noticeProblems(page: Page | Frame, content: string): Promise<string[]> {
  return page.evaluate((content) => {
    const out: string[] = [];
    const notice = document.querySelector('.unknown-slide');
    const below = document.querySelector(content);
    if (!notice || !below) return [`no ${notice ? content : 'notice'}`];
    const n = notice.getBoundingClientRect();
    const c = below.getBoundingClientRect();
    if (c.top < n.bottom - 0.5)
      out.push(`the notice (bottom ${n.bottom.toFixed(1)}) covers ${content} (top ${c.top.toFixed(1)})`);
    // Nothing else of the page over the notice either (the hit test inside its rounded corners and at its foot).
    for (const [x, y] of [
      [n.left + 10, n.top + 10],
      [n.right - 10, n.bottom - 10],
      [(n.left + n.right) / 2, n.bottom - 4],
    ] as const) {
      const hit = document.elementFromPoint(x, y);
      if (hit && !notice.contains(hit))
        out.push(
          `at (${x.toFixed(0)}, ${y.toFixed(0)}) the page shows ${hit.tagName.toLowerCase()}.${hit.className} over the notice`,
        );
    }
    for (const t of notice.querySelectorAll('a, button')) {
      const r = t.getBoundingClientRect();
      if (r.width < 44 || r.height < 44)
        out.push(`${t.textContent}: ${r.width.toFixed(0)}x${r.height.toFixed(0)} < 44x44`);
      const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
      if (hit !== t && !t.contains(hit)) out.push(`${t.textContent} is covered at its centre`);
    }
    return out;
  }, content);
}
