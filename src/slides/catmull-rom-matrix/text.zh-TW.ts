import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: 'Catmull-Rom 樣條矩陣',
  notes: `推導方式和 Bézier 一樣：拿 Hermite 矩陣，餵給它由四個點組成的 Hermite 幾何資訊。P(0) = p2、P(1) = p3、P′(0) = s(p3 − p1)、P′(1) = s(p4 − p2)：這就是畫面上的切線矩陣 T(s)，而 Hermite 乘上 T(s) 就是 Catmull-Rom 矩陣。s 是張力；通常 s = 1/2。

拖曳 s 滑桿，看 T(s) 和乘積的數字一起改變，右邊那段曲線變緊（s 小）或甩開（s 大）；淡色曲線是 s = 1/2，用來比較。大聲驗算一個元素：乘積的左上角是 2·0 + (−2)·0 + 1·(−s) + 1·0 = −s。元素按鈕一次建構乘積的一個元素，並標亮它用到的 H 的那一列和 T(s) 的那一行；指向 Catmull-Rom 矩陣的一個元素，會標亮它所乘的點 p_j。

提問：Catmull-Rom 矩陣的哪一列永遠不隨 s 改變？為什麼？（最後一列：u = 0 時只有常數列有作用，而不論 s 是多少，P(0) = p2。）還有：s = 0 時剩下什麼？（切線為零：這段曲線是從 p2 到 p3 的平滑階梯，在兩端都停下。）`,
} satisfies Translation<typeof en>;
