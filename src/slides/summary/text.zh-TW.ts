import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '總結：從關鍵影格到中間影格',
  notes: `整條流程放在一張投影片上。動畫師設定關鍵影格；一條空間曲線（這裡用 Catmull-Rom）通過它們；弧長表把距離轉成曲線參數；速度曲線說明每個時刻走到哪裡；以等時間對它取樣，就得到中間影格。

拖曳一個關鍵影格：後面每個階段都會更新。把速度曲線在正弦、拋物線和等速之間切換，看中間影格（那些點）擠在一起或散開。每個階段都連結回它的投影片。

提問：要讓角色在半路停頓一下，你會改哪個階段？（只要改速度曲線：路徑不變。）延伸閱讀：Parent 第 3 章與附錄 B；Igarashi、Moscovich 與 Hughes 關於空間關鍵影格的論文。`,
} satisfies Translation<typeof en>;
