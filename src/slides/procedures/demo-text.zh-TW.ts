import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: '關鍵影格（深色）、中間影格（淡色）、手的路徑',
  pickKey: '1. 指定關鍵影格：選一個關鍵影格',
  interp: '2. 內插的種類',
  interpLabels: {
    linear: '線性',
    catmullRom: 'Catmull-Rom',
    hermite: 'Hermite，平的切線',
    bezier: 'Bézier',
  },
  speed: '3. 速度曲線',
  speedLabels: { constant: '等速', ease: '緩入緩出' },
  inbetweens: '4. 電腦產生每個間隔的中間影格數',
  keyLegend: (n) => `關鍵影格 ${n}：根節點位置 x、y 與關節角度（正向運動學）`,
  names: {
    linear: '線性內插：手的路徑在關鍵影格處有尖角',
    catmullRom: 'Catmull-Rom 內插：通過每個關鍵影格的平滑路徑',
    hermite: '切線為平的 Hermite 內插：手臂在每個關鍵影格停下',
    bezier: 'Bézier 曲線：通過關鍵影格 1 和 4，關鍵影格 2 和 3 只負責拉',
  },
  notes: {
    linear: '線性：在姿勢空間中以直線連接關鍵影格；手的路徑在關鍵影格處有尖角。',
    catmullRom: 'Catmull-Rom：通過每個關鍵影格的平滑曲線。',
    hermite: '切線為平的 Hermite：通過每個關鍵影格，手臂在每一個都會停下。',
    bezier:
      'Bézier 是逼近，不是內插：它只通過關鍵影格 1 和 4；關鍵影格 2 和 3 是拉著曲線的控制點，所以手臂永遠不會擺出那兩個姿勢。',
  },
  describe: (key, name, ease, frames) =>
    `平面手臂的四個關鍵影格，正在編輯關鍵影格 ${key}；${name}；${ease ? '緩入緩出，所以中間影格在開頭和結尾附近擠在一起' : '等速，所以中間影格在姿勢空間中間距均勻'}；共 ${frames} 個影格。`,
} satisfies Translation<typeof en>;
