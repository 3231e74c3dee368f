import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  bullets: ['把時間之類的參數對應到弧長', '最簡單的形式是沿路徑等速前進', 's 是沿空間曲線的弧長；t 是時間'],
  speedCurve: '速度曲線',
  profiles: { constant: '等速', ease: '緩入緩出' },
  marks: '每隔相等 Δt 一個點',
  now: '目前',
  question: '緩入緩出時，點是怎麼分佈的？',
  prediction: '你的預測',
  guesses: { even: '均勻分佈，和等速一樣', bunched: '在兩端擠在一起' },
  right: '正確：',
  no: '不對：',
  answer: '在兩端擠在一起，也就是 s(t) 平（慢）的地方。',
  pathCaption: '路徑：弧長 s',
  plotCaption: '距離–時間圖 s(t)',
  nowValue: (t, s, L) => `t = ${t} → s = ${s}，L = ${L}`,
  describe: (t, s, L, percent, constant) =>
    `在時間 t = ${t} 時，點已沿長度 ${L} 的路徑走了 s = ${s}（${percent} %），${constant ? '以等速前進' : '緩入緩出'}。`,
} satisfies Translation<typeof en>;
