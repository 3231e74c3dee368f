import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  goodCaption: '想要的結果：Catmull-Rom 樣條',
  badCaption: '不想要的結果',
  badLegend: '不想要的結果',
  badLabels: { linear: '線性（折角）', lagrange: 'Lagrange，5 次（過衝）' },
  overshoot: '過衝：路徑高出最高的關鍵影格、或低於最低的關鍵影格多少：',
  question: '動畫師會想要哪一個？另一個出了什麼問題？',
  answer: ['需要一種平滑、又讓使用者能控制的內插'],
  key: (n) => `關鍵影格 ${n}`,
  badCaptionLinear: '不想要的結果：線性（每個關鍵影格都有折角）',
  badCaptionLagrange: '不想要的結果：Lagrange 多項式（過衝）',
  readout: (good, linear, bad) =>
    `Catmull-Rom ${num(good, 2)}，${linear ? '線性' : 'Lagrange'} ${num(bad, 2)}`,
  describeGood: (over) =>
    `一條通過六個關鍵影格的平滑 Catmull-Rom 路徑；它最多高出最高的關鍵影格或低於最低的 ${num(over, 2)}。`,
  describeLinear: '六個關鍵影格之間以直線相連：路徑在每個關鍵影格都有折角，物體在那裡會突然轉向。',
  describeLagrange: (over) =>
    `一個通過六個關鍵影格的 5 次多項式：在關鍵影格之間，它超出最高或最低的關鍵影格 ${num(over, 2)}。`,
} satisfies Translation<typeof en>;
