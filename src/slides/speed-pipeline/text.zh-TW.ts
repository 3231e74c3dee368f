import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '速度控制',
  notes: `現在把兩部分合起來：弧長表和速度曲線。像課程投影片那樣由右往左讀這條鏈：一個時間 t*，速度曲線給出到那時應該走過的弧長 s*，表格把 s* 轉成參數 u*，曲線再給出點 P(u*)。

拖曳 t 或按 K。一個游標貫穿所有階段：左邊是速度曲線，中間是表格（u 對 s），右邊是路徑上的點。把速度曲線切換成緩入緩出：只有第一個階段改變，表格不變。拖曳一個關鍵影格：只有表格和路徑改變。

提問：哪個階段由動畫師設計，哪個由電腦推導？（動畫師畫速度曲線；表格只由空間曲線決定。）`,
} satisfies Translation<typeof en>;
