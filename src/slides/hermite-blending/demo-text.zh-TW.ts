import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: (tangentNote) => `P(u) 是四個加權向量，從 O 開始頭尾相接（實際長度）；切線${tangentNote}`,
  parameter: '參數 u',
  weight: '權重',
  describe: (u, weights, x, y) =>
    `在 u = ${num(u, 2)} 時，p1、p2、p′1、p′2 的權重為 ${weights.join('、')}；它們的加權和 P(u) = (${x}, ${y})，落在曲線上。`,
} satisfies Translation<typeof en>;
