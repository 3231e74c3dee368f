import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: 'Catmull-Rom 樣條',
  notes: `用 Hermite（和 Bézier）時，設計者必須手動讓相鄰的切線共線才能得到 C1：很繁瑣。Catmull-Rom 內建 C1：pᵢ 的切線是 s(pᵢ₊₁ − pᵢ₋₁)，平行於兩個鄰點之間的弦。控制點比 Hermite 或 Bézier 少，但自由度也較低：切線不能自己設定。

選一段：四個圈起來的點（pᵢ₋₁、pᵢ、pᵢ₊₁、pᵢ₊₂）是唯一會影響它形狀的點；拖曳圈外的點，標亮的那一段不會動。拖曳張力 s：0 時曲線變成直線段，在每個點停下，1 時則甩得很開。把端點切換成「額外的點」，拖曳 p0 和 p7 來控制第一段和最後一段。「張力」在不同工具裡意思不同：three.js 的 CatmullRomCurve3 把 (p2 − p0) 乘上它的張力，所以它的數值就是我們的 s；基數樣條（cardinal spline）的工具用 c，切線為 (1 − c)/2 · (pᵢ₊₁ − pᵢ₋₁)，所以 s = (1 − c)/2，它們的 c = 0 就是我們的 s = 1/2。

先問（畫面上有，附「揭曉」）：s = 0 時曲線會怎樣？（切線 s(pᵢ₊₁ − pᵢ₋₁) 消失：變成直線段，而且曲線在每個點都停下；揭曉時畫出的等 u 刻度會在每個點擠在一起。）s 越大越鬆：切線越長，曲線甩得越開。

提問：p3 上的切線箭頭平行於哪一條線？（從 p2 到 p4 的弦。）還有：用了 Catmull-Rom 之後，每個節點上我們有什麼？（一個位置和一條切線：也就是一組 Hermite 的設定。）`,
} satisfies Translation<typeof en>;
