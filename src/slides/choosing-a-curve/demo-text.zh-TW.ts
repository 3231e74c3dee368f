import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  aspects: {
    interpolation: '內插與逼近',
    complexity: '複雜度：效率與彈性',
    continuity: '連續性',
    local: '全域控制與局部控制',
  },
  names: {
    catmullRomThrough: 'Catmull-Rom：通過各點（吻合資料）',
    bezierPulled: 'Bézier：被各點拉過去（設計）',
    lagrange: 'Lagrange',
    catmullRom: 'Catmull-Rom',
    linear: '線性曲線段',
    natural: '自然三次樣條',
  },
  verdicts: {
    none: '答案：',
    both: '不完全對：只有 Lagrange 整條都變。',
    lagrange: '正確：Lagrange 整條都變，Catmull-Rom 只在 p4 附近變。',
    neither: '不完全對：Catmull-Rom 只在 p4 附近變，Lagrange 則整條都變。',
  },
  cost: (segments, degree) =>
    `${segments === 1 ? '一段' : `${segments} 段`} ${degree} 次：每個點每個座標 ${degree} 次乘加；${segments === 1 ? '多一個點就要升高次數' : '多一個點只是多一段'}`,
  bullets: [
    '內插與逼近：吻合資料與設計',
    '複雜度：效率與彈性；一般來說三次就夠了',
    '連續性',
    '全域控制與局部控制',
  ],
  compare: '比較',
  question: '拖曳 p4：哪一條曲線會整條都變？',
  prediction: '你的預測',
  guesses: { both: '兩條都會', lagrange: '只有 Lagrange 多項式', neither: '都不會：只有 p4 附近' },
  caption: '比較',
  through: '通過全部 7 個點',
  misses: (by) => `最多偏離一個點 ${num(by, 2)}`,
  joints: (k) => `接點 C${k}`,
  dragAPoint: '拖曳一個點',
  moved: (percent) => `${percent}% 動了`,
  fact: (name, fact) => `${name}：${fact}`,
  before: (name) => `拖曳前的 ${name}（淡色）`,
  answer: (lagrange, catmullRom) =>
    `把 p4 抬高 0.3，Lagrange 會動 ${lagrange}%，除了節點以外全部都動（全域）；Catmull-Rom 只動 ${catmullRom}%，從 p2 到 p6（局部）。`,
  describe: (aspect, facts) => `${aspect}，同樣 7 個點。${facts.join('。')}。`,
} satisfies Translation<typeof en>;
