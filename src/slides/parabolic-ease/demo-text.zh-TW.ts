import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  vCaption: 'v(t)：面積為 1 的梯形；拖曳 t1 和 t2',
  aCaption: 'a(t)：A、0、−D：四次跳動',
  aCaptionJumps: (n) => `a(t)：A、0、−D：${n} 次跳動`,
  aHidden: 'a(t)：A、0、−D',
  question: '加速度會跳幾次？',
  prediction: '你的預測',
  guesses: { none: '不會跳', two: '兩次', four: '四次' },
  right: '正確：',
  no: '不對：',
  whereFour: '在 0 處 0 → A，在 t1 處 A → 0，在 t2 處 0 → −D，在 1 處 −D → 0',
  whereTwo: '在 0 處、在 t1 = t2 處（A 直接變 −D）以及在 1 處',
  answer: (mark, n, where) => `${mark}${n} 次：${where}。正弦則跳兩次。`,
  knotAt: (key, t) => `${key} 在 t = ${t}`,
  texJump: '（跳動）',
  velocityJumpsAt: (t) => `速度在 t = ${t} 跳動`,
  jumpAt: (t, from, to) => `在 t = ${t} 從 ${from} 跳到 ${to}`,
  describeAccel: (n, jumps) => `加速度：${n} 次跳動，${jumps.join('；')}。`,
  area: (a) => `面積 = ${a}`,
  describe: (A, t1, v0, t2, D, area) =>
    `速度以 A = ${A} 上升到 t1 = ${t1}，保持在 v0 = ${v0} 直到 t2 = ${t2}，然後每單位時間下降 ${D} 到 0。梯形的面積，也就是走過的距離，是 ${area}。`,
} satisfies Translation<typeof en>;
