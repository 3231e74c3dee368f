import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: '你的速度曲線在路徑上（賽跑：正弦、拋物線）',
  lanes: { sine: '正弦', parabolic: '拋物線', yours: '你的' },
  sCaption: 's(t)：拖曳這些點',
  vCaption: 'v(t) = ds/dt',
  aCaption: 'a(t)：每個點都有一次跳動',
  note: '一條通過你的點的單調三次曲線：t 和 s 只會增加，所以物體永遠不會倒退。',
  preset: '預設',
  choose: '請選擇…',
  presets: {
    constant: 's = t：等速',
    sine: '正弦緩動',
    'sine+linear': '正弦 + 線性，k1 = 0.25，k2 = 0.75',
    parabolic: '拋物線，t1 = 0.3，t2 = 0.7',
    easeInQuad: 's = t²：t1 = t2 = 1 的拋物線',
    easeOutQuad: 's = 1 − (1 − t)²：t1 = t2 = 0 的拋物線',
    easeInOutQuad: 't1 = t2 = ½ 的拋物線',
    easeInOutSine: '正弦緩動，用函式庫的名稱',
    easeInCubic: 's = t³',
    easeOutCubic: 's = 1 − (1 − t)³',
    easeInOutCubic: '4t³，再對稱鏡射',
    smoothstep: '3t² − 2t³（三次 Hermite）',
  },
  presetOption: (name, note) => `${name}：${note}`,
  startsAtRest: '從靜止開始',
  stopsAtRest: '停到靜止',
  race: '賽跑',
  addPoint: '加一個點',
  deleteLast: '刪除最後一個點',
  download: '下載 speed-curve.json',
  jsonLabel: 'JSON（若下載被封鎖，請選取並複製）',
  peaks: '峰值',
  raceOut: '賽跑',
  point: (n) => `點 ${n}`,
  pointAt: (n, t, s) => `點 ${n} 在 t = ${t}，s = ${s}`,
  raceValue: (t, mine, sine, parabolic) => `在 t = ${t}：你的 s = ${mine}，正弦 ${sine}，拋物線 ${parabolic}`,
  kinks: (points, n, largest) =>
    `三次曲線段以相同的斜率、但不同的曲率相接：v 在你的 ${points} 個點上各有一個尖角，所以 a 在那裡跳了 ${n} 次（最大 ${largest}）。`,
  noKinks: '沒有內部的點：只有一段三次曲線，v 沒有尖角。',
  describeAccel: (jumps, n, peak) =>
    `你的曲線的加速度：${jumps} 次跳動，其中 ${n} 次在三次曲線段相接的點上。|a| 峰值 ${peak}。`,
  peaksValue: (v, a, v0, v1) => `v = ${v}，|a| = ${a}；v(0) = ${v0}，v(1) = ${v1}`,
  describe: (list, peak, atRest) =>
    `一條從 (0, 0) 到 (1, 1) 的單調速度曲線${list ? `，通過 ${list}` : '，一條直線'}。峰值速度 ${peak}${atRest ? '；它從靜止開始' : ''}。`,
  scrubNames: ['正弦', '拋物線', '你'],
} satisfies Translation<typeof en>;
