import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  guesses: {
    all: '兩條曲線都整條動',
    near: '兩條都只有 p3 附近動',
    split: 'Lagrange 整條動，Catmull-Rom 只有 p3 附近動',
  },
  verdicts: {
    none: '答案：',
    all: '不完全對：Catmull-Rom 只在 p3 附近動。',
    near: '不完全對：Lagrange 多項式整條都動。',
    split: '正確：左邊是全域，右邊是局部。',
  },
  question: '拖曳 p3：每條曲線的哪個部分會動？',
  prediction: '你的預測',
  answer: (crEnd) =>
    `面板下方的權重說明了原因（P(u) = Σ wᵢ(u) pᵢ）：p3 的 Lagrange 權重從 u = 0 到 1 都不為零，只在其他節點為零；它的 Catmull-Rom 權重在 u = ${num(crEnd, 2)} 之後剛好為 0，也就是只涵蓋 p3 周圍的四段。`,
  lagrangeWeights: 'Lagrange 權重對 u',
  catmullRomWeights: 'Catmull-Rom 權重對 u',
  moved: '移動：',
  lagrangeGlobal: 'Lagrange（全域）',
  catmullRomLocal: 'Catmull-Rom（局部）',
  focus: '畫出權重的點',
  threshold: '標亮曲線移動超過此值的部分',
  bullets: ['淡色：拖曳前的曲線', '粗線：移動了的部分'],
  nothingYet: '還沒有：拖曳一個點',
  movedValue: (percent, max) => `曲線的 ${percent}%（以 u 等間隔計），最多移動 ${num(max, 2)}`,
  describeSide: (name, text) => `${name}通過 7 個點。自上次拖曳以來：${text}。`,
  weightCaption: (lagrange, k) => `${lagrange ? 'Lagrange' : 'Catmull-Rom'}：p${k} 的權重（粗線）`,
  revealFirst: '權重對 u：請先揭曉',
  describeWeights: (lagrange, k, a, b) =>
    `7 個點各自對 u 的權重；p${k} 的權重已標亮，在 u 從 ${num(a, 2)} 到 ${num(b, 2)} 之間不為零${lagrange ? '，只在其他節點為零' : '，其他地方剛好為零'}。`,
  weightsHidden: '揭曉答案時會畫出權重。',
} satisfies Translation<typeof en>;
