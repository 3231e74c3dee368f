import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  grades: { close: '很接近：就是這個隆起', shape: '形狀對了', far: '差很多：看看 s(t) 的斜率' },
  caption: '正弦緩動的間距圖',
  vCaption: 'v(t)：畫出草圖',
  aCaption: 'a(t)：兩次跳動',
  yourV: (t) => `你在 t = ${t} 的 v`,
  sinCaption: 'sin(α)，−π/2 ≤ α ≤ π/2',
  now: '目前',
  frames: '影格數（等時間間隔）',
  peaks: '峰值',
  question: '先畫出 v(t) = ds/dt 的草圖：在 v 圖上拖曳五個點。',
  untouched: '未改動（v = 1，等速）：',
  rms: (untouched, rms, percent, grade) =>
    `${untouched}均方根誤差 ${rms} = 峰值 π/2 的 ${percent} %：${grade}。`,
  note: 'a(t) 是 v 的斜率，在 t = 0 從 0 跳到 π²/2 ≈ 4.93。',
  vOverSketch: 'v(t) 疊在你的草圖（灰色）上',
  describeSketch: (values, shown) =>
    `你畫的 v(t) 草圖：${values.map(([v, t]) => `t = ${t} 時 ${v}`).join('、')}${shown ? '；真正的 v(t) = π/2 sin(tπ) 從 0 升到 t = 0.5 時的 π/2，再降回 0。' : '。'}`,
  describe: (n) =>
    `${n} 格的正弦緩入緩出：記號在路徑兩端擠在一起。速度從 0 升到 t = 0.5 時的 π/2 ≈ 1.57，再降回 0；加速度在最開頭和最結尾最大，為 ±4.93。`,
  describeSin: '正弦在 −π/2 到 π/2 之間從 −1 升到 1；游標顯示目前時間的 α = tπ − π/2。',
  scrubSin: 'sin(α) 在 α = tπ − π/2 的游標：拖曳以設定 t',
} satisfies Translation<typeof en>;
