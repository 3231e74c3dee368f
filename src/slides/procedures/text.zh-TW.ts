import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '關鍵影格動畫的步驟',
  notes: `整個流程放在一起看。一：指定關鍵影格；這裡用正向運動學，設定手臂每個關節的角度。二：選擇內插的種類。三：選擇速度曲線。四：電腦產生中間影格，也就是那些淡色的複本。

選一個關鍵影格，移動它的滑桿：所有中間影格同時更新。把線性換成 Catmull-Rom，看手的路徑在關鍵影格處的尖角消失。把速度換成緩入緩出，看淡色的複本在開頭和結尾擠在一起。

提問：用 Bézier 時，為什麼手臂永遠不會剛好到達關鍵影格 2 和 3？（它們是拉著曲線的控制點；這是逼近曲線。）還有，用 Hermite 平的切線時，動作在每個關鍵影格會怎樣？（會停下來。）`,
} satisfies Translation<typeof en>;
