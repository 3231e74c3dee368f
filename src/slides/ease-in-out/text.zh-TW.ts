import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '緩入緩出曲線',
  notes: `現在假設動作在運動曲線的開頭和結尾從靜止開始、停到靜止。速度曲線 s(t) 在兩端是平的。

用電腦的方式讀這張圖：在時間上取等間隔的取樣（垂直線），往上碰到曲線，再橫向到 s 軸：那就是那一格所需的弧長。s 軸上和路徑上的記號在兩端擠在一起。改變影格數。

提問：哪一格移動得最遠？（中間那一格。）s(t) 在 t = 0 和 t = 1 的斜率必須是什麼？（零：物體是靜止的。）`,
} satisfies Translation<typeof en>;
