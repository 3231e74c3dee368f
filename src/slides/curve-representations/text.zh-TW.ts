import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '曲線表示法的種類',
  notes: `同一個單位圓的三種寫法。顯式 y = f(x) 每個輸入只有一個輸出，所以圓需要兩個函數，一半一個。隱式 f(x, y) = 0 適合用來檢查一個點。參數式 x = cos u、y = sin u 則依序產生各點。

在左邊面板把 x 往 ±1 滑：兩個分支會合，斜率變成無限大，超過 ±1 就完全沒有 y。在中間面板拖著探測點穿過圓：f 的正負號告訴你在圓內、圓上還是圓外。按「播放」（或 K），看 u 一個接一個地產生點。

提問：要依序畫出曲線上的 100 個點，你會用哪一種形式？要檢查滑鼠是否在曲線上，又用哪一種？（參數式用來產生，隱式用來檢查。）`,
} satisfies Translation<typeof en>;
