import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  tex: { explicit: '顯式：', implicit: '隱式：', parametric: '參數式：' },
  explicitPros: ['適合產生點', '每個輸入只有一個輸出：圓需要兩個函數'],
  implicitPros: ['適合檢查一個點是否在曲線上', '不適合產生一連串的點'],
  parametricPros: ['適合產生一連串的點', '對 x 可以是多值的：一個式子就表示整個圓'],
  good: '優點：',
  bad: '缺點：',
  upper: '+√ 上半圓',
  lower: '−√ 下半圓',
  probe: '探測點',
  fProbe: 'f(探測點) =',
  pointsPerTurn: '每圈產生的點數（0 < u < 2π）',
  paValue: (u, x, y, k, n) => `${num(u, 2)} → (${num(x, 2)}, ${num(y, 2)})，第 ${k} 個點，共 ${n} 個`,
  describeParametric: (u, x, y, k, n) =>
    `u = ${num(u, 2)}：點 (cos u, sin u) = (${num(x, 2)}, ${num(y, 2)})；目前已產生 ${n} 個點中的 ${k} 個，沿著圓依序排列。`,
  exNone: '無（|x| > 1）',
  exOne: '只有 0，斜率 ∞',
  exTwo: (a, b) => `+${num(a, 2)} 或 ${num(b, 2)}：兩個輸出`,
  describeExplicit: (x, text) =>
    `以上半圓和下半圓兩個顯式函數表示的圓。在 x = ${num(x, 2)} 時，y 為${text}。`,
  on: 'f ≈ 0：探測點在圓「上」',
  inside: 'f < 0：在圓「內」',
  outside: 'f > 0：在圓「外」',
  where: { on: '上', inside: '內', outside: '外' },
  describeImplicit: (x, y, f, where) =>
    `探測點位於 (${num(x, 2)}, ${num(y, 2)})：f = ${num(f, 2)}，所以它在圓${where}。`,
} satisfies Translation<typeof en>;
