import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '組合 Bézier 曲線',
  notes: `兩段 Bézier 曲線共用點 p4：第 1 段用 p1..p4，第 2 段用 p4..p7。曲線在那裡永遠是連續的，但只有在接點兩旁的控制點 p3 和 p5 與它共線時，斜率才會連續。

把接點設成「自由」，拖曳 p3 或 p5：p4 上的兩個箭頭（第 1 段的終點切線和第 2 段的起點切線）會分開，曲線出現折角。切換到「保持共線」：拖曳 p3 時 p5 會繞到另一側，折角消失（G1），但如果兩邊距離不同，速率仍然會跳。「等距」讓 p5 與 p3 對稱，得到 C1。

先問（問題在畫面上，有三個答案可選）：p3 和 p5 要在哪裡，接點才會平滑？再按下一鍵（或「揭曉」按鈕）揭曉答案。`,
} satisfies Translation<typeof en>;
