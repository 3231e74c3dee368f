import type { Translation } from '../../i18n';
import type en from './text';

export default {
  title: '局部控制：複合曲線段',
  notes: `不要用一個多項式通過所有點，而是把曲線分成幾段，每段是一個簡單的參數式曲線，並在段與段相接處保持連續：位置、切線、曲率。

每段的顏色交替；每個接點標示它保持了什麼，是從兩段在那裡的導數算出來的。切換方法：線性只保持位置（C0），Catmull-Rom 還保持切線（C1），自然三次樣條連曲率也保持（C2）。拖曳一個點，看哪幾段會改變。

提問：自然樣條處處 C2，Catmull-Rom 只有 C1。自然樣條為此付出了什麼代價？（拖曳一個點：每一段都會動；它的控制不再是局部的。）`,
} satisfies Translation<typeof en>;
