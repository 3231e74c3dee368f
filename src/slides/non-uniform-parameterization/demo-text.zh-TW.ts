import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  bullets: ['一般來說，參數空間中等間隔的取樣點，在曲線上並不等間隔'],
  fraction: 's 以長度 L 的比例計，取目前這一個時間步。',
  steps: '每隔相等 Δt 一個點',
  question: '預測：均勻 u 的物體在哪一段跑得最快？為什麼？',
  byU: '均勻 u：u = t',
  byS: '均勻弧長：s = L·t',
  plotCaption: '每單位 u 沿曲線的速率',
  average: '平均 L',
  step: (dt, u, s) => `在這一步 Δt = ${dt} 中，均勻 u 走了路徑的 ${u} %，均勻 s 走了 ${s} %`,
  tag: (u, percent) => `u = ${u}，路徑的 ${percent} %`,
  describe: (t, speed, average, u, s) =>
    `在 t = ${t} 時：均勻 u 的物體位於 u = ${t}，那裡的速率 |P′(u)| 是 ${speed}（平均 ${average}）；在這一個時間步中，它走了路徑的 ${u} %，均勻弧長的物體走了 ${s} %。`,
  answer: (from, length, L, segments) =>
    `關鍵影格 ${from} 到關鍵影格 ${from + 1}，最長的那一段（長度 ${length}，全長 ${L}）。${segments} 段中的每一段不論長短，都分到同樣的 Δu = 1/${segments}，所以那裡的 |P′(u)| 最大。`,
  scrubU: '均勻 u 的物體：沿著路徑拖曳以設定 t',
  scrubS: '均勻弧長的物體：沿著路徑拖曳以設定 t',
} satisfies Translation<typeof en>;
