import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  bullets: [
    '給定 u₁ 和 u₂，求 arclength(u₁, u₂)',
    '給定弧長 s 和 u₁，求 u₂ 使得 arclength(u₁, u₂) = s',
    '對大多數曲線無法解析求解，例如 B 樣條',
  ],
  problem: '問題',
  problems: { length: '求弧長', inverse: '求 u₂' },
  arcLength: '弧長 s',
  pathCaption: '曲線 P(u)：弧（精確值）與天真的猜測',
  plotCaption: '弧長 = |P′(u)| 下方的面積；紅色方框：猜測值 (u₂ − u₁)·L',
  precise: (a, b, exact) => `精確值 arclength(${a}, ${b}) = ${exact}`,
  chord: (chord, off) => `弦 |P(u₂) − P(u₁)| = ${chord}（差 ${off}）`,
  uniformGuess: (guess, off, L) => `(u₂ − u₁)·L = ${guess}（差 ${off}），L = ${L}`,
  describeLength: (a, b, exact, chord, guess) =>
    `在 u1 = ${a} 和 u2 = ${b} 之間，曲線長 ${exact}；直的弦長 ${chord}，均勻猜測 (u2 − u1)·L 為 ${guess}。`,
  clamped: '（曲線先結束了：限制在 u = 1）',
  preciseU2: (u, len, past) => `精確值 u₂ = ${u}：arclength(u₁, u₂) = ${len}${past}`,
  naive: (u, len, off) => `天真的 u₁ + s/L = ${u}：它的弧長是 ${len}，差 ${off}`,
  naiveBox: (L) => `L = ${L}：天真的猜測就是 [u₁, u₁ + s/L] 上高度為 L 的方框`,
  describeInverse: (u1, s, u2, naive, len) =>
    `從 u1 = ${u1} 起，弧長 ${s} 在 u2 = ${u2} 結束；天真的 u1 + s/L = ${naive} 卻走了 ${len}。`,
} satisfies Translation<typeof en>;
