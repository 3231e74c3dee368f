import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  guesses: {
    smooth: '平滑地通過',
    corners: '一個尖角，全速通過',
    stops: '一個尖角，而且在那裡停下',
  },
  verdicts: {
    none: '切線 s(p_{i+1} − p_{i−1}) 都是 0：各段是直線，曲線在每個點都停下。',
    smooth: '不完全對：s = 0 時每條切線都是 0，所以各段是直線，曲線在每個點都停下。',
    corners: '對一半：是帶尖角的直線段，但不是全速：切線是 0，所以它在每個點都停下。',
    stops: '正確：每條切線 s(p_{i+1} − p_{i−1}) 都是 0，所以每段都是直線，並從靜止開始、停到靜止。',
  },
  caption: (tangentNote) => `Catmull-Rom 樣條；圓圈：所選曲線段的四個點；${tangentNote}`,
  bullets: ['內建 C1 連續的內插三次樣條', '控制點比 Hermite／Bézier 少，但自由度也較低'],
  segment: '曲線段',
  segmentValue: (i) => `p${i} → p${i + 1}，由 p${i - 1}…p${i + 2} 決定`,
  tension: '張力 s：s 越大越鬆',
  ends: '端點切線',
  endsLabels: { extrapolate: '外插', extra: '額外的點 p0、p7' },
  otherTools: '其他工具：',
  question: 's = 0 時，曲線在每個點會怎樣？',
  prediction: '你的預測',
  ticksBunch: '刻度（u 等間隔）在每個點都擠在一起：那裡的速率是 0。',
  showS0: '顯示 s = 0',
  others: (three, cardinal) => `three.js 張力 ${three}，基數樣條 c ${cardinal}`,
  describe: (s, seg, names, c1, extrapolated) =>
    `通過 6 個點、張力 s = ${s} 的 Catmull-Rom 樣條；從 p${seg} 到 p${seg + 1} 的第 ${seg} 段只由 ${names.join('、')} 決定。` +
    `它在 p${seg} 的切線平行於從 ${names[0]} 到 ${names[2]} 的弦。${c1 ? '每個接點都是 C1。' : 's = 0 時切線消失，曲線在每個點都停下。'}` +
    `端點切線：${extrapolated ? '外插' : '來自額外的點 p0 和 p7'}。`,
} satisfies Translation<typeof en>;
