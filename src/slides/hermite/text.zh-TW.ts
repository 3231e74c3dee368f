import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: 'Hermite 曲線的建構',
  notes: `Hermite 曲線是每個座標一個三次多項式，Pₓ(u) = aₓu³ + bₓu² + cₓu + dₓ，由四個條件決定：兩個端點 P(0)、P(1)，以及兩端的切線 P′(0)、P′(1)。四條方程式、四個未知數。

拖曳 p1、p2，以及箭頭尖端 P′(0) 和 P′(1)（箭頭畫成實際長度的三分之一）。右邊每個條件都填入目前的數字，下面是課程給的 a、b、c、d 的解。在 x 和 y 分量之間切換：同樣的公式，分別套用在每個座標上。

提問：把 P′(0) 拉長成兩倍，但不改變方向。p1 附近的曲線會怎樣？哪些係數會變？（曲線離開 p1 時更陡，鼓得更遠；c 直接改變，a 和 b 則跟著補償，讓曲線仍然結束在 p2。）`,
} satisfies Translation<typeof en>;
