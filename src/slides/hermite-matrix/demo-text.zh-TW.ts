import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: (tangentNote) => `在接點共用 p′2 的複合 Hermite 曲線；${tangentNote}`,
  segment: '第 i 段',
  segments: { '1': 'i = 1：p1 → p2', '2': 'i = 2：p2 → p3' },
  parameter: '參數 u',
  describe: (k, u, x, y) =>
    `兩段通過 p1、p2、p3 的 Hermite 曲線，在 p2 共用切線。標亮的是第 ${k} 段，從 p${k} 到 p${k + 1}；在 u = ${num(u, 2)} 時位於 (${x}, ${y})。`,
  rowOfM: (weight, row) => ` × ${weight}（M 的第 ${row} 列）`,
  mEntry: (row, column, value, term) => `M 第 ${row} 列第 ${column} 行：${value}，乘以 ${term}`,
  bEntry: (row, term, axis) => `B 第 ${row} 列（${term}），${axis}`,
} satisfies Translation<typeof en>;
