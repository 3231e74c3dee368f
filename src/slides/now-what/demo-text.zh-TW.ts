import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  names: { uniformU: '均勻 u', uniformS: '等速', ease: '緩入緩出' },
  lower: { uniformU: '均勻 u', uniformS: '等速', ease: '緩入緩出' },
  bullets: ['我們有了關鍵影格或點', '我們有了指定空間曲線的方法', '接下來要指定沿曲線前進的速度'],
  marks: '每隔相等 Δt 一個點',
  tag: (rule, percent) => `${rule}：路徑的 ${percent} %`,
  covered: (name, percent) => `${name}已走了 ${percent} %`,
  describe: (t, said) => `在 t = ${t} 時，同一條曲線上：${said.join('；')}的路徑。`,
  scrub: (name) => `${name}的物體：沿著路徑拖曳以設定 t`,
} satisfies Translation<typeof en>;
