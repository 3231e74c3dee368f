import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  stages: {
    keys: '關鍵影格',
    curve: '空間曲線（Catmull-Rom）',
    table: '弧長表',
    speed: '速度曲線',
    frames: '中間影格',
  },
  speedCurve: '速度曲線',
  eases: { sine: '正弦', parabolic: '拋物線', constant: '等速' },
  frames: '中間影格（影格數）',
  references: '參考文獻',
  parent: {
    before: 'R. Parent，《',
    title: 'Computer Animation: Algorithms and Techniques',
    after: '》，第 3 章與附錄 B。',
  },
  igarashi: {
    before: 'T. Igarashi、T. Moscovich、J. F. Hughes，〈',
    title: 'Spatial Keyframing for Performance-driven Animation',
    after: '〉，SCA 2005。',
  },
  caption: '關鍵影格 → 曲線 → 表格 → 速度 → 中間影格',
  keysValue: (n) => `動畫師設定的 ${n} 個關鍵影格`,
  curveValue: (length) => `通過每個關鍵影格，長度 ${length}`,
  tableValue: (rows) => `${rows} 列：s ↔ u`,
  speedValue: (ease, peak) => `${ease}：s(t)，v 峰值 ${peak}`,
  framesValue: (n) => `t 分成 ${n} 步：${n + 1} 個影格，含頭尾兩端`,
  describe: (length, keys, ease, n, constant) =>
    `一個角色以${ease}速度曲線，沿著一條長度 ${length}、通過 ${keys} 個關鍵影格的 Catmull-Rom 曲線跑；等時間間隔的 ${n} 個中間影格${constant ? '間距均勻' : '在兩端附近擠在一起'}。`,
} satisfies Translation<typeof en>;
