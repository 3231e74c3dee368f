import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  slopeNone: '無（p1 = p2）',
  slopeVertical: '垂直',
  caption: (tangentNote) => `控制多邊形與曲線；${tangentNote}：P′(0)/3、P′(1)/3`,
  tex: { hermite: 'Hermite ', conversion: '轉換 ', bezier: 'Bézier ' },
  bullets: ['用四個控制點取代端點和切線', 'p1 和 p4 在曲線上；p2 和 p3 不在曲線上'],
  casteljau: '在 u 處做 de Casteljau：q = p 的線性內插，r = q 的線性內插',
  hodoCaption: '速端曲線：P′(u) 的曲線，從 O 畫起',
  hEntry: (row, column, term) => `H 第 ${row} 列第 ${column} 行：乘以 ${term}`,
  cEntry: (row, column, term) => `C 第 ${row} 列第 ${column} 行：乘以 p${column}，得到 ${term}`,
  mbEntry: (row, column) => `M_B 第 ${row} 列第 ${column} 行：乘以 p${column}`,
  describeHodograph: (from, to, u, d, speed) =>
    `Bézier 曲線的速端曲線：從原點畫出 P′(u)，是一條類似拋物線的二次曲線，從 3(p2 − p1) = ${from} 到 3(p4 − p3) = ${to}。在 u = ${u} 時，P′ = ${d}，速率 ${speed}。`,
  tangentAt0: (d, slope) => `${d}，斜率 dy/dx = ${slope}`,
  describe: (p1, p4, d0, u, at) =>
    `Bézier 曲線從 p1 ${p1} 到 p4 ${p4}；它以 P′(0) = ${d0}（p2 − p1 的三倍）離開 p1 朝向 p2，並從 p3 的方向抵達 p4。在 u = ${u} 時曲線位於 ${at}`,
  casteljauLands: (gap) => `；de Casteljau 的三輪內插${gap === null ? '剛好' : `相距 ${gap} `}落在曲線上。`,
  end: '。',
} satisfies Translation<typeof en>;
