import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '3 維空間曲線的參數化',
  notes: `空間曲線就是把一個參數 u 對應到三個座標：P(u) = (x, y, z)，其中 x = P_x(u)、y = P_y(u)、z = P_z(u)，u 從 0 到 1。

移動 u 滑桿：點沿著左邊的曲線跑，右邊三個座標函數在同一個 u 讀出它的 x、y、z。拖曳背景旋轉 3 維視角；拖曳一個控制點，看三張圖一起改變。

提問：曲線在 3 維空間中繞來繞去，但 x(u)、y(u)、z(u) 每一個都只是單變數的普通函數。為什麼這正是參數式的一大優點？（每個座標對 u 都是單值的，即使曲線本身折返也一樣。）`,
} satisfies Translation<typeof en>;
