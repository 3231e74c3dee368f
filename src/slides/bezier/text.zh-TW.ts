import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: 'Bézier 曲線',
  notes: `同一套方法的另一個變形：不用兩個端點和兩條切線，而是四個控制點。p1 和 p4 在曲線上；p2 和 p3 不在曲線上，只負責拉。切線藏在多邊形裡：P′(0) = 3(p2 − p1)，P′(1) = 3(p4 − p3)。基底矩陣是 Hermite 矩陣乘上一個轉換矩陣，所以 Bézier 是 Hermite 的變形。

拖曳 p2：p1 上的箭頭永遠指向 p2，長度是那條邊的三倍（畫成實際長度的三分之一，所以剛好停在 p2）。拖曳 p4，曲線的端點完全跟著走。打開 de Casteljau 再移動 u 滑桿：三輪線性內插剛好落在曲線上。注意課程在「（續）」那張投影片把 p1..p4 改成 p0..p3（P′(0) = 3(p1 − p0)）；畫面上我們維持 p1..p4。

提問：為什麼說它比 Hermite 有「更一致的控制旋鈕」？（四個輸入都是點，用同樣的方式拖曳，單位也相同；不必去猜切線長度。）還有：u = 0 的斜率在哪裡？（沿著割線 p1p2：dy/dx = (y2 − y1)/(x2 − x1)。）`,
} satisfies Translation<typeof en>;
