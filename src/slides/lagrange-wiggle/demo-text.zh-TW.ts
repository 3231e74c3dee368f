import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  guesses: { ends: '兩端附近的平坦區', peak: '峰頂，x = 0', flank: '鐘形的兩側' },
  where: { ends: '在兩端附近的平坦區', peak: '在峰頂', flank: '在鐘形的兩側、節點之間' },
  wrongAt: (n, where, at, error) => `P${n} ${where}出錯（${at}）：誤差 ${num(error, 2)}。`,
  noWiggle: (head, spline, knots) =>
    `${head}這大約和樣條的誤差（${num(spline, 2)}）差不多：只有 ${knots} 個節點時，兩者都跟不上鐘形；還沒有擺盪。`,
  wiggle: (head, ratio, spline) => `${head}是樣條誤差（${num(spline, 2)}）的 ${ratio} 倍：這就是擺盪。`,
  lagrangeCaption: 'Lagrange 多項式',
  splineCaption: '自然三次樣條',
  original: '原始函數 1/(1+25x²)',
  lagrangeSeries: 'Lagrange Pₙ',
  splineSeries: '自然樣條',
  degree: '次數 n（n + 1 個等間隔節點）',
  question: 'Pₙ 通過同樣的節點。它在哪裡出錯？',
  prediction: '你的預測',
  theAnswer: '答案：',
  right: (n) => `正確，在 n = ${n} 時。`,
  notAt: (n) => `在 n = ${n} 時不是：見下方。`,
  error: (e, off) => `誤差 ${num(e, 2)}${off === 'up' ? ' ↑ 超出圖外' : off === 'down' ? ' ↓ 超出圖外' : ''}`,
  lagrangeError: (n, e) => `Lagrange P${n}：誤差 ${num(e, 2)}`,
  lagrangeHidden: (n) => `Lagrange P${n}：？`,
  splineError: (e) => `自然樣條：誤差 ${num(e, 2)}`,
  notWiggly: '還沒有擺盪，但已經是非局部的：每個節點都會移動整個多項式。',
  tooWiggly: '擺盪太大，而且是非局部的：每個節點都會移動整個多項式。這個方法不好。',
  smallError: (n, e) => `P${n}：誤差 ${num(e, 2)}`,
  smallHidden: (n) => `P${n}：？`,
  describeSmall: (n, e, x) => `鐘形上的 P${n}：最大誤差 ${num(e, 2)}，在 x = ±${num(x, 2)} 附近。`,
  describeSmallHidden: (n) => `P${n}，揭曉答案前隱藏。`,
  describeLeft: (knots, answer) => `鐘形 1/(1+25x²) 上的 ${knots} 個等間隔節點。${answer}`,
  describeLeftHidden: (knots, n) =>
    `鐘形 1/(1+25x²) 上的 ${knots} 個等間隔節點；多項式 P${n} 在你預測之前隱藏。`,
  describeRight: (knots, e) => `通過同樣 ${knots} 個節點的自然三次樣條，與鐘形的差距不超過 ${num(e, 2)}。`,
} satisfies Translation<typeof en>;
