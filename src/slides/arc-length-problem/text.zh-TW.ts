import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '弧長重新參數化',
  notes: `要以我們選的速度移動，就要用弧長把空間曲線重新參數化。有兩個問題：給定 u1 和 u2，求 arclength(u1, u2)；以及反過來，給定弧長 s 和 u1，求 u2 使得 arclength(u1, u2) = s。

弧長是速率 |P′(u)| 的積分：也就是圖下塗色的面積。對大多數曲線（B 樣條、我們的 Catmull-Rom）來說，這個積分沒有封閉形式。滑動 u1 和 u2，把精確值和兩個天真的猜測比較：直的弦，以及假設參數化是均勻的 (u2 − u1)·L。然後切換到反問題，滑動 s。

提問：什麼時候弦是好的猜測？（當這一段很短或幾乎是直的；它永遠會低估。）那 (u2 − u1)·L 什麼時候才對？（只有在速率固定的地方，而這幾乎從不發生。）`,
} satisfies Translation<typeof en>;
