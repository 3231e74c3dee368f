import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  names: {
    linear: '線性',
    lagrange: 'Lagrange',
    hermite: 'Hermite*',
    bezier: 'Bézier',
    catmullRom: 'Catmull-Rom',
    natural: '自然樣條',
  },
  yes: '是',
  no: '否',
  all7: '全部 7 個',
  twoAndTangents: '2 個 + 2 條切線',
  none: '不連續',
  caption: '六種方法、七個點；Bézier 只碰到 p1、p4、p7',
  headers: ['方法', '通過各點', '局部', '連續性', '每段的點數'],
  show: (name) => `顯示${name}`,
  goTo: (name) => `${name}：前往它的投影片`,
  footnote:
    '* 使用 Catmull-Rom 切線的 Hermite：它疊在 Catmull-Rom 曲線底下。連續性：不論點怎麼放，該方法在每個接點保證的連續性（Lagrange：單一多項式，沒有接點）。† 接點兩旁的控制點對稱時為 C1。',
  measured: '在這七個點的接點上實際量測',
  measuredName: (name) => `${name}：`,
  range: (name, lo, hi) => `${name}（y 從 ${lo} 到 ${hi}）`,
  noCurve: '沒有曲線',
  describe: (lo, hi, shown) =>
    `七個點，y 從 ${lo} 到 ${hi}。顯示：${shown.length ? shown.join('；') : '沒有曲線'}。超出各點範圍的過衝顯示出哪些方法會擺盪。`,
} satisfies Translation<typeof en>;
