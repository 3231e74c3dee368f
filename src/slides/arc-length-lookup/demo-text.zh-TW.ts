import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  bullets: ['給定弧長，求參數值', '找出表中與這個弧長最接近的項目', '或取它前後的 u 做線性內插'],
  target: 's*（佔長度的比例）',
  intervals: '表格間隔數 N',
  lookup: '查表方式',
  modes: { nearest: '最近的項目', linear: '線性內插', newton: '牛頓法（Newton–Raphson）' },
  modeNames: { nearest: '最近列', linear: '線性內插', newton: '牛頓法' },
  pathCaption: '曲線上的各列 · 圓圈：精確的 s* · 點：查表結果',
  tableCaption: '弧長表',
  step: '下一步',
  finish: '完成',
  restart: '重新開始',
  search: (s, n, sh) => `搜尋 s* = ${s}：它介於第 0 列（s = 0）和第 ${n} 列（s = ${sh}）之間。`,
  below: (k, mid, sm, s, lo, hi) =>
    `第 ${k} 步：第 ${mid} 列的 s 是 ${sm} < s* = ${s}：保留第 ${lo} 到第 ${hi} 列。`,
  above: (k, mid, sm, s, lo, hi) =>
    `第 ${k} 步：第 ${mid} 列的 s 是 ${sm} ≥ s* = ${s}：保留第 ${lo} 到第 ${hi} 列。`,
  bracket: (lo, hi) => `找到搜尋區間：第 ${lo} 列和第 ${hi} 列`,
  interpolate: (part, whole) => `；在兩列之間的 ${whole} 中內插 ${part}。`,
  takeNearer: '；取較近的一列。',
  newtonFrom: (u, steps) => `；從線性內插的 u = ${u} 做牛頓法：${steps.join('；')}。`,
  newtonStep: (i, u, bisect, off) => `${i}：u = ${u}（${bisect ? '二分，偏差' : '偏差'} ${off}）`,
  errNearest: (u, offU, offS) => `最近列：u = ${u}，u 偏差 ${offU}，沿曲線偏差 ${offS}`,
  errLinear: (u, offU, offS) => `線性內插：u = ${u}，u 偏差 ${offU}，沿曲線偏差 ${offS}`,
  errNewton: (iterations, off) => `牛頓法：從線性內插的 u 迭代 ${iterations} 次，沿曲線偏差 ${off}`,
  describeDone: (s, rows, lo, hi, mode, u, exact) =>
    `在 ${rows} 列的表格中查 s* = ${s}：搜尋結束於第 ${lo} 列和第 ${hi} 列之間；${mode}得到 u = ${u}，精確答案是 ${exact}。`,
  describeSearching: (s, rows, k, lo, hi) =>
    `在 ${rows} 列的表格中查 s* = ${s}：${k} 步之後，答案介於第 ${lo} 列和第 ${hi} 列之間。`,
  yourU: '你的 u：',
} satisfies Translation<typeof en>;
