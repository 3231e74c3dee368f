import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: 'Hermite 樣條的混合函數',
  notes: `每一條三次 Hermite 樣條都是四個混合函數的線性組合：把 Uᵀ M 看成一列，點 P(u) 就是這一列乘上幾何資訊 p1、p2、p′1、p′2。

移動 u 滑桿。圖上的游標讀出四個權重；曲線上，四個加權後的向量從原點 O 開始頭尾相接，各用它函數的顏色，而且剛好落在 P(u) 上。u = 0 時只有 p1 的權重是 1；u = 1 時只有 p2 的權重是 1。切線的權重在兩端都是零：切線塑造中段，永遠不會移動端點。

提問：前兩個權重永遠相加為 1。為什麼一定要這樣？（曲線不能取決於原點在哪裡：把每個點都平移同樣的量，曲線也必須跟著平移；切線是差值，所以它們的權重加起來是多少都可以。）`,
} satisfies Translation<typeof en>;
