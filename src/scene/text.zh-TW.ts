import type { Translation } from '../i18n';
import type en from './text';

export default {
  handleAt: (label, coords) => `${label}，位於 (${coords})`,
  plotOf: (y, x) => `${y} 對 ${x} 的圖`,
  noWebgl: '這個瀏覽器關閉了 WebGL：這是一張靜態圖。控制項和公式仍可使用。',
  webglLost: '繪圖環境遺失了：在恢復之前是一張靜態圖。控制項仍可使用。',
} satisfies Translation<typeof en>;
