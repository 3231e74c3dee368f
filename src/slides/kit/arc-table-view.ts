import type { ArcLengthTable } from '../../math';
import { num } from '../../scene/formula/formula';
import { el } from './layout';
import './arc-table-view.css';
import kitText from './text';

/**
 * The lecture's two-column table (u, arc length) as a real HTML table. Long tables are summarised:
 * at most `rows` lines, always the first and last row, the rows around the highlighted ones, and a
 * "⋮" line for every gap. Row elements are made once and rewritten in place (drag-safe).
 */
export class ArcTableView {
  readonly el: HTMLTableElement;
  private readonly lines: { tr: HTMLTableRowElement; u: HTMLTableCellElement; s: HTMLTableCellElement }[] =
    [];

  constructor(
    parent: HTMLElement,
    private readonly rows = 11,
    caption = kitText.table.caption,
  ) {
    this.el = el('table', 'arc-table', parent);
    el('caption', '', this.el, caption);
    const head = el('tr', '', el('thead', '', this.el));
    el('th', '', head, 'u').scope = 'col';
    el('th', '', head, kitText.table.arcLength).scope = 'col';
    const body = el('tbody', '', this.el);
    for (let i = 0; i < rows; i++) {
      const tr = el('tr', '', body);
      this.lines.push({ tr, u: el('td', '', tr), s: el('td', '', tr) });
    }
  }

  /** Show `table`; rows listed in `focus` are highlighted (class is-focus) and kept visible. */
  set(table: ArcLengthTable, focus: readonly number[] = [], digits = 2): void {
    const last = table.u.length - 1;
    const shown = visibleRows(last, focus, this.rows);
    let line = 0;
    shown.forEach((r, k) => {
      if (k > 0 && r > shown[k - 1]! + 1) this.write(line++, '⋮', '⋮', 'is-gap');
      if (line < this.rows) {
        const u = table.u[r]!;
        this.write(
          line++,
          u.toFixed(last > 100 ? 4 : last > 10 ? 3 : 1),
          num(table.s[r]!, digits),
          focus.includes(r) ? 'is-focus' : '',
        );
      }
    });
    for (; line < this.rows; line++) this.lines[line]!.tr.hidden = true;
  }

  private write(i: number, u: string, s: string, cls: string): void {
    const l = this.lines[i];
    if (!l) return;
    l.tr.hidden = false;
    l.tr.className = cls;
    if (l.u.textContent !== u) l.u.textContent = u;
    if (l.s.textContent !== s) l.s.textContent = s;
  }
}

/**
 * Which of the rows 0..last to show in `budget` lines (gaps "⋮" count as lines): all if they fit,
 * else 0, last, the focus rows and their neighbours outwards, or the first rows when nothing is in focus.
 */
function visibleRows(last: number, focus: readonly number[], budget: number): number[] {
  if (last + 1 <= budget) return Array.from({ length: last + 1 }, (_, i) => i);
  const set = new Set<number>([0, last]);
  const cost = (): number => {
    const s = [...set].sort((a, b) => a - b);
    return s.length + s.filter((r, k) => k > 0 && r > s[k - 1]! + 1).length;
  };
  const centres = focus.length ? focus.filter((f) => f >= 0 && f <= last) : [0];
  for (const c of centres) set.add(c);
  for (let d = 1; d <= last; d++) {
    let grew = false;
    for (const c of centres)
      for (const r of [c + d, c - d]) {
        if (r < 0 || r > last || set.has(r)) continue;
        set.add(r);
        if (cost() > budget) {
          set.delete(r);
          continue;
        }
        grew = true;
      }
    if (!grew && cost() >= budget - 1) break;
  }
  return [...set].sort((a, b) => a - b);
}
