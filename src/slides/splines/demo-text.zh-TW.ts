import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: (tangentNote) => `同樣五個點、四條內插曲線；${tangentNote}`,
  names: {
    lagrange: 'Lagrange 多項式（4 次）',
    catmullRom: 'Catmull-Rom 樣條',
    natural: '自然三次樣條',
    hermite: 'Hermite，p3 的切線由你決定',
  },
  bullets: [
    '樣條是分段多項式',
    '有彈性的鋼絲會讓彎曲能量最小',
    '盡量讓曲率為零，否則讓彎曲平均',
    '三次：能做到 C1 的最低次數',
  ],
  energy: '彎曲能量（越小越平滑）：',
  tension: 'Catmull-Rom 張力 s',
  costsMore: (extra) => `你的切線比自然樣條的多花了 ${num(extra, 1)}。`,
  equals: '你的切線等於自然樣條的：同一條曲線，能量最小。',
  describe: (lagrange, tension, catmullRom, natural, hermite) =>
    `五個點以四種方式相連。彎曲能量：Lagrange ${num(lagrange, 1)}，Catmull-Rom（s = ${tension}）${num(catmullRom, 1)}，自然樣條 ${num(natural, 1)}（最小），p3 切線經過編輯的 Hermite ${num(hermite, 1)}。`,
  tangentAtP3: 'p3 的切線',
} satisfies Translation<typeof en>;
