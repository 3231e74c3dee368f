import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  names: { linear: '線性', catmullRom: 'Catmull-Rom', natural: '自然三次' },
  keeps: ['不連續：有缺口', 'C0：位置', 'C1：切線', 'C2：曲率'],
  none: '不連續',
  bullets: ['把一條曲線分成多段', '每一段都用參數式表示', '保持段與段之間的連續性：位置、切線、曲率'],
  joinedBy: '曲線段的連接方式',
  everyJointKeeps: '每個接點保持',
  lastDragMoved: '上次拖曳移動了',
  caption: '曲線段',
  segment: (n) => `第 ${n} 段`,
  moved: (segments, total) => `${total} 段中的第 ${segments.join('、')} 段（淡色：拖曳前）`,
  nothingYet: '還沒有：拖曳一個點',
  global: '全域：自然樣條在每個接點都保持曲率（C2），代價是：一次拖曳會移動每一段。',
  local: (most) => `局部：一次拖曳只會移動該點旁邊的曲線段（最多 ${most} 段）。`,
  captionOf: (name, segments, joints) => `${name}：${segments} 段，接點 ${joints.join('、')}`,
  describe: (name, segments, points, joints) =>
    `${name}曲線，共 ${segments} 段，通過 ${points} 個點。段與段之間的接點為 ${joints.map((k, j) => `p${j + 2} 處 ${k}`).join('、')}。`,
} satisfies Translation<typeof en>;
