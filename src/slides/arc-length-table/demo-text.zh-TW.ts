import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  lines: {
    length: '長度 L − L_N',
    linear: '位置，線性查表',
    newton: '位置，再加 1 步牛頓法',
  },
  bullets: ['以很小的參數間隔對曲線取樣', '計算取樣點之間的距離', '建一張曲線的弧長表'],
  samples: '取樣數 N',
  table: '表格',
  precise: '精確值',
  preciseSeries: '精確值',
  feltCaption: 's = t 的速率：N 列的線性查表與精確值',
  positionOff: '位置偏差',
  afterNewton: '做一步牛頓法之後',
  pathCaption: '取樣點之間的弦',
  tableCaption: '弧長表',
  error: '誤差',
  plotCaption: '以 m 計的誤差對 N：總長度，以及 s = t 時的位置',
  samplesValue: (n) => `N = ${n} 個取樣點`,
  totals: (n, length) => `N = ${n}：長度 ${length}`,
  errorValue: (error, percent) => `誤差 ${error}（短了 ${percent} %）`,
  describe: (n, total, L, error) =>
    `在 u 等間隔的 ${n + 1} 個取樣點之間有 ${n} 條弦；它們的總長 ${total} 比精確長度 ${L} 短了 ${error}。`,
  describeFelt: (L, offs) =>
    `用線性查表時，s = t 的速率在表格的每一列都會跳；精確的反算則讓它保持在 L = ${L}。速率最多偏差${offs.map(([p, n]) => `（N = ${n}）${p} %`).join('、')}。`,
} satisfies Translation<typeof en>;
