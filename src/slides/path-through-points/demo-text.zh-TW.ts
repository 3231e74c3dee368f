import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: '通過各點的路徑；點是影格',
  problem: '問題：產生一條在指定時間通過各點、動作平滑的路徑。',
  solution: '解法',
  stages: {
    curve: '1. 產生一條空間曲線',
    even: '2. 沿曲線平均分佈各點',
    speed: '3. 速度控制：讓各點隨時間變化',
  },
  frames: '影格數',
  gaps: '沿曲線的間距',
  gapsValue: (lo, hi) => `最短 ${num(lo, 3)}，最長 ${num(hi, 3)}`,
  say: {
    curve: 'u 等間隔：影格在短的曲線段擠在一起，在長的曲線段散開。',
    even: '弧長等間隔：影格間距均勻，速度固定。',
    speed: '時間上緩入緩出：影格在開頭和結尾擠在一起，在中間散開。',
  },
  describe: (frames, say, lo, hi, length) =>
    `一條通過 5 個點的平滑曲線，標出 ${frames} 個影格。${say}在長度 ${num(length, 2)} 的路徑上，間距從 ${num(lo, 3)} 到 ${num(hi, 3)}。`,
} satisfies Translation<typeof en>;
