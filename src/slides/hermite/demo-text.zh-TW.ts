import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: (tangentNote) => `Hermite 曲線；${tangentNote}：P′(0)/3、P′(1)/3`,
  component: '分量',
  solution: '解：',
  describe: (p1, p2, t1, t2) =>
    `一條三次 Hermite 曲線，從 p1 ${p1} 到 p2 ${p2}，沿著 P′(0) = ${t1} 離開，沿著 P′(1) = ${t2} 抵達。`,
} satisfies Translation<typeof en>;
