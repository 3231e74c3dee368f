import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  c1Short: 'C1：平滑',
  c1Long: 'C1：兩側方向相同、速率也相同',
  g1Short: '只有 G1',
  g1Long: 'G1：方向相同，但速率會跳（不是 C1）',
  noKink: (degrees) => `看不出折角：兩條切線相差不到 ${degrees}°`,
  kinkShort: '折角！',
  kinkLong: '折角：斜率不連續（只有 C0）',
  guesses: {
    anywhere: '任何地方：接點永遠是平滑的',
    collinear: '在通過 p4 的同一直線上',
    mirrored: '在通過 p4 的同一直線上，且與 p4 等距',
  },
  verdicts: {
    none: '答案：',
    anywhere: '不完全對：曲線永遠在 p4 相接（C0），但 p3 和 p5 隨便放的話，斜率會在那裡跳。',
    collinear: '斜率的部分正確：在同一直線上，兩條切線的方向一致（G1）。但除非間距也相等，速率仍然會跳。',
    mirrored:
      '正確，而且是最強的答案：在同一直線上且間距相等，兩條切線就相等（C1）；光是共線就已經消除了折角（G1）。',
  },
  caption: (tangentNote) => `第 1 段：p1..p4，第 2 段：p4..p7；${tangentNote}`,
  bullets: ['相鄰曲線段的控制點必須共線，才能避免斜率不連續'],
  joint: '接點 p4 兩旁的 p3 和 p5',
  joints: { free: '自由', collinear: '保持共線', mirrored: '共線且等距' },
  endOf1: '→ 第 1 段的終點',
  separator: '，',
  startOf2: '→ 第 2 段的起點',
  angle: (degrees) => `切線夾角（從 ${degrees}° 起算折角）：`,
  speed: '右／左速率比：',
  question: 'p3 和 p5 要在哪裡，接點才會平滑？',
  prediction: '你的預測',
  texCollinear: ' 共線',
  atP4: (verdict) => `在 p4：${verdict}`,
  describe: (at, verdict, degrees, ratio) =>
    `兩段 Bézier 曲線在 p4 ${at} 相接：${verdict}。兩側的切線相差 ${degrees} 度；接點之後的速率是之前的 ${ratio} 倍。`,
} satisfies Translation<typeof en>;
