import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '速度控制',
  notes: `速度控制把時間之類的參數對應到弧長：s 是沿著空間曲線的弧長，t 是時間。最簡單的形式是沿著路徑等速前進：s 與 t 成正比，在距離–時間圖上是一條直線。

按 K 播放。兩個面板上跑的是同一個游標：路徑上的點，剛好就是圖在目前 t 的高度。點是等時間間隔；在路徑上它們間距均勻，因為圖是一條直線。切換到緩入緩出，看點在路徑的兩端擠在一起，正好是圖變平的地方。

提問：在圖上，速度要從哪裡讀？（s(t) 的斜率。平表示慢，陡表示快；直線表示等速。）`,
} satisfies Translation<typeof en>;
