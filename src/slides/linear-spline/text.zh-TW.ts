import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '線性分段多項式',
  notes: `最簡單的樣條：點與點之間的直線段。每一段的形式是 P(u) = (1 − u) p1 + u p2，這是向量方程式：同樣兩個權重同時用在 x 和 y 上。

用滑桿移動 u，或按「播放」：點沿著標亮的那一段滑動，圖上的游標讀出兩個權重，p1 的 1 − u 和 p2 的 u。拖曳這些點：權重不會改變，變的只是它們所加權的東西。

提問：兩個混合函數處處相加為 1。如果不是這樣，會出什麼問題？（所有點一起移動時，曲線不會跟著一起移動。）還有：這條曲線用在動畫上有什麼問題？（尖角：速度在每個點都會跳，只有 C0。）`,
} satisfies Translation<typeof en>;
