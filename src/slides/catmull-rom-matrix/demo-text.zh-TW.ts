import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: (tangentNote) => `這個 s 下的 p2 → p3 曲線段（淡色：s = 1/2）；${tangentNote}`,
  tension: '張力 s（通常為 1/2）',
  derivation: '推導：',
  tex: { hermite: 'Hermite ' },
  crEntry: (row, column) => `Catmull-Rom 第 ${row} 列第 ${column} 行：乘以 p${column}`,
  lectureEntry: (row, column, value) => `Catmull-Rom 第 ${row} 列第 ${column} 行：${value}，乘以 p${column}`,
  describe: (s, t0, t1, top) =>
    `一段從 p2 到 p3、張力 s = ${s} 的 Catmull-Rom 曲線：它以切線 ${t0} = s(p3 − p1) 離開 p2，以切線 ${t1} = s(p4 − p2) 抵達 p3。Catmull-Rom 矩陣的第一列是 ${top.join('、')}。`,
} satisfies Translation<typeof en>;
