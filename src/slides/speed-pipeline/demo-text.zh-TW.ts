import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  speedCurve: '速度曲線',
  intervals: '表格間隔數 N',
  profiles: { constant: '等速', ease: '緩入緩出' },
  speedCaption: '速度曲線：t* → s*',
  tableCaption: '弧長表：s* → u*',
  pathCaption: '曲線：u* → P(u*)',
  describe: (t, s, L, u, x, y) =>
    `在 t* = ${t} 時，速度曲線要求走到全長 ${L} 中的 s* = ${s}；表格給出 u* = ${u}；點是 P(u*) = (${x}, ${y})。`,
  scrubPoint: '點 P：沿著曲線拖曳以設定 t*',
  scrubSpeed: '速度曲線的游標 t*：拖曳以設定 t*',
  scrubTable: '弧長表的游標 s*/L：拖曳以設定 t*',
} satisfies Translation<typeof en>;
