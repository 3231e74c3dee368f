import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '樣條與其他內插形式',
  notes: `回顧到目前為止的每一種曲線，都通過同樣的七個點。內插：曲線有沒有通過這些點？局部控制：移動一個點是否只改變幾段？接點的連續性，以及一段曲線由幾個點決定。（其餘內容見 Parent 的附錄 B.4。）

把各種方法打開或關掉；拖曳一個點，看哪些曲線整條都變（Lagrange、自然樣條），哪些只有附近變。這裡的 Hermite 用的是 Catmull-Rom 的切線，所以它剛好疊在 Catmull-Rom 曲線底下：就是它周圍的光暈。Bézier 曲線只碰到 p1、p4 和 p7；其他點是它的控制多邊形。點一下方法的名稱，回到它的投影片。

提問：你會給動畫師哪一種？為什麼？（通常是 Catmull-Rom：內插、局部控制、C1，除了關鍵影格之外什麼都不用設定；自然樣條更平滑，但它是全域的。）`,
} satisfies Translation<typeof en>;
