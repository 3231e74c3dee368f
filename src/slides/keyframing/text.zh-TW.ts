import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '關鍵影格動畫',
  notes: `動畫師指定重要的影格，也就是關鍵影格；電腦以內插自動產生其間的中間影格。

沿著時間軸拖曳播放頭：停在菱形上，看到的是動畫師設的關鍵影格；菱形之間，是電腦做出來的影格。打開洋蔥皮，一次看到所有中間影格，再改改中間影格的數量。

提問：中間影格為零時，播放起來是什麼樣子？（從一個關鍵影格跳到下一個：也就是傳統的「姿勢測試」。）接著拖曳一個關鍵影格，看它附近的每個中間影格跟著移動。`,
} satisfies Translation<typeof en>;
