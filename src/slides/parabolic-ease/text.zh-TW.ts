import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '用積分避開正弦函數',
  notes: `正弦計算昂貴，也難以控制。改成選擇加速度：到 t1 之前是固定的 A，到 t2 之前為零（以 v0 等速），t2 之後是固定的減速度。積分一次：速度是一個梯形。再積分一次：s(t) 是拋物線、直線、再拋物線。

在速度圖上拖曳 t1 和 t2。梯形的面積就是走過的距離，而它必須是 1：這決定了 v0 = 2/(1 + t2 − t1)。各階段相接處的速度必須相等，V1 = V2，所以 A·t1 = −D·(1 − t2)：課程把 D 寫成有正負號的加速度，減速時為負。

提問：當 t1 趨近 0 時，A 會怎樣？（它會無限增大：瞬間起動，又回到等速曲線的衝擊。）`,
} satisfies Translation<typeof en>;
