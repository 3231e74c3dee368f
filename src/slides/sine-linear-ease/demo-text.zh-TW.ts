import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: '間距圖',
  vCaption: 'v(t)：拖曳 k1、k2',
  aCaption: 'a(t)：在 k1、k2 平滑',
  aHidden: 'a(t)',
  cruise: '等速段',
  question: 'a(t) 在 k1 和 k2 會跳嗎？',
  prediction: '你的預測',
  guesses: { jumps: '會，跳一階', smooth: '不會，連續' },
  right: '正確：',
  no: '不對：',
  answer: '兩側的 a 都是 0：每個四分之一正弦都平平地接上等速段。',
  knotAt: (key, t) => `${key} 在 t = ${t}`,
  velocityJumps: '速度本身跳動',
  by: (v) => `跳 ${v}`,
  describeAccel: (jumps, k1, k2) =>
    `正弦–線性緩動的加速度：它在 t = 0 和 t = 1 跳動（${jumps.join('、')}），而在 k1 = ${k1} 和 k2 = ${k2} 處平順地通過 0，也就是四分之一正弦接上等速段的地方。`,
  cruiseValue: (v, a) => `v = 1/f = ${v}，|a| 峰值 = ${a}`,
  easesIn: (k1) => `緩入到 t = ${k1}`,
  startsAbruptly: '突然起動（k1 = 0）',
  easesOut: (k2) => `從 t = ${k2} 開始緩出`,
  stopsAbruptly: '突然停下（k2 = 1）',
  describe: (easeIn, cruise, easeOut, f) =>
    `正弦緩入、等速、正弦緩出：物體${easeIn}，中間以 ${cruise} 等速前進，然後${easeOut}。這些段走了 f = ${f}；除以 f 讓 s(1) = 1。`,
} satisfies Translation<typeof en>;
