import { num, type Translation } from '../../i18n';
import type en from './demo-text';

export default {
  viewCaption: 'P(u)：拖曳背景旋轉視角',
  bullets: ['一條通過 3 維空間中 6 個控制點的 Catmull-Rom 曲線'],
  describe: (u, x, y, z) =>
    `一條通過 6 個點的 3 維曲線；在 u = ${num(u, 2)} 時，點位於 x = ${x}、y = ${y}、z = ${z}。旁邊的圖把 x、y、z 畫成 u 的三個函數。`,
} satisfies Translation<typeof en>;
