import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '等速曲線',
  notes: `最簡單的速度曲線：s(t) = t。每秒走的距離都一樣：如果單位是公尺和秒，就是以 1 m/s 移動。

播放，看路徑上的記號：等時間間隔就得到沿路徑等距的步伐。再看速度圖：它在 t = 0 從 0 跳到 1，在 t = 1 又跳回 0。改變影格數：間距仍然均勻。

提問：真實的物體在 t = 0 會感覺到什麼？（無限大的加速度，一次衝擊：這就是課程說它太過簡單的原因。）`,
} satisfies Translation<typeof en>;
