import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: '間距圖：等時間間隔的記號在兩端擠在一起',
  plotCaption: '對 t 等間隔取樣 → 每一格的弧長 s',
  series: '緩入緩出 s(t)',
  bullets: [
    '假設動作在運動曲線的開頭從靜止開始、在結尾停到靜止',
    '在時間上等間隔的取樣，決定了每一格所需的弧長',
  ],
  frames: '影格數（等時間間隔）',
  first: '第一格',
  middle: '中間那格',
  firstValue: (ds) => `Δs = 路徑的 ${ds}`,
  middleValue: (ds, times) => `Δs = ${ds}，是第一格的 ${times} 倍`,
  describe: (n, first, mid) =>
    `等時間間隔 ${n} 格的緩入緩出：第一格和最後一格只移動路徑的 ${first}，中間那格移動 ${mid}。路徑上和 s 軸上的記號都在兩端擠在一起。`,
} satisfies Translation<typeof en>;
