import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: '線性分段多項式：標亮 p1 → p2 這一段',
  plotCaption: '兩個基底（混合）函數',
  weight: '權重',
  w1: '1 − u（p1）',
  w2: 'u（p2）',
  describe: (points, u, x, y) =>
    `通過 ${points} 個點的直線段。在第一段 u = ${num(u, 2)} 處，P 是 ${num(1 - u, 2)} 倍的 p1 加上 ${num(u, 2)} 倍的 p2：(${num(x, 2)}, ${num(y, 2)})。`,
} satisfies Translation<typeof en>;
