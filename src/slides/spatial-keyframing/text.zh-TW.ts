import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '範例：空間關鍵影格',
  notes: `Igarashi、Moscovich 與 Hughes，〈Spatial Keyframing for Performance-driven Animation〉，SCA 2005。不把關鍵姿勢綁在某個時間點，而是把每個關鍵姿勢綁在 3 維空間中的一個位置：就是那四個標記。游標在空間中移動時，姿勢跟著混合，這是在姿勢空間中的內插（這裡用徑向基底函數，在每個標記上完全吻合）。

拖曳游標（左邊面板裡的拖曳點；拖曳背景可以旋轉視角）。在標記上，手臂剛好擺出那個關鍵姿勢；在標記之間則是混合。按「錄製」再移動游標：這條路徑就是一段表演。按「播放」依時鐘重播；錄下的路徑會存在永久連結裡。

提問：這個方法的時間在哪裡？（來自表演者的手：動畫師即時把動作演出來，而不是在時間軸上擺關鍵影格。）`,
} satisfies Translation<typeof en>;
