import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  bullets: [
    '一個 n 次多項式可以讓曲線通過 n + 1 個點：這裡 n = 2，三個點',
    '要內插的控制點：(u₁,\u00a0x₁)、(u₂,\u00a0x₂)、(u₃,\u00a0x₃)',
    '3 條線性方程式，3 個未知數',
    '稱為 Lagrange 內插',
  ],
  knotsApart: (i, gap) =>
    `u${i} 和 u${i + 1} 至少保持 ${gap} 的距離：在同一個 u 上，兩條方程式會要求兩個不同的 x（無解）。`,
  eachRow: '每一列是某個節點上的 [u², u, 1]。',
  describe: (a, b, c, points) =>
    `一條拋物線 x(u) = ${a}u² + ${b}u + ${c}，通過三個點 ${points.map((p) => `(${num(p[0]!, 2)}, ${num(p[1]!, 2)})`).join('、')}。`,
} satisfies Translation<typeof en>;
