/**
 * "Did you mean …?" for a mistyped slide id: the registry id closest to what was asked for, by
 * edit distance. Pure (no DOM), so the deck and its tests share it.
 */

/**
 * Optimal string alignment distance: the fewest insertions, deletions, substitutions and swaps of
 * two neighbouring characters that turn `a` into `b` (a swap is the commonest typo, `wiggel`, so it
 * counts as one edit, not two). O(|a|·|b|) time, three rows of memory.
 */
export function editDistance(a: string, b: string): number {
  if (a === b) return 0;
  if (a.length === 0) return b.length;
  if (b.length === 0) return a.length;
  let before = new Array<number>(b.length + 1).fill(0); // row i - 2
  let prev = Array.from({ length: b.length + 1 }, (_, j) => j); // row i - 1
  let row = new Array<number>(b.length + 1).fill(0);
  for (let i = 1; i <= a.length; i++) {
    row[0] = i;
    for (let j = 1; j <= b.length; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      let d = Math.min(prev[j]! + 1, row[j - 1]! + 1, prev[j - 1]! + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1])
        d = Math.min(d, before[j - 2]! + 1);
      row[j] = d;
    }
    [before, prev, row] = [prev, row, before];
  }
  return prev[b.length]!;
}

/**
 * The id in `ids` nearest to `asked`, or null when none is near enough to be what was meant: at
 * most a third of the asked text's length in edits (at least 1, at most 4), so `lagrange-wigle`
 * finds `lagrange-wiggle` but `xyz` suggests nothing. Case and blanks around it are ignored; a tie
 * goes to the id first in lecture order.
 */
export function closestId(asked: string, ids: readonly string[]): string | null {
  const a = asked.trim().toLowerCase();
  if (a === '') return null;
  const limit = Math.min(4, Math.max(1, Math.floor(a.length / 3)));
  let best: string | null = null;
  let bestD = limit + 1;
  for (const id of ids) {
    const d = editDistance(a, id);
    if (d < bestD) {
      best = id;
      bestD = d;
    }
  }
  return best;
}
