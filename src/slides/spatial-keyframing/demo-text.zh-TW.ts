import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  poses: ['伸手', '揮手', '垂下', '蜷曲'],
  spaceCaption: '3 維空間中的標記與游標',
  poseCaption: '混合後的姿勢',
  clock: '重播',
  bullets: ['把關鍵姿勢綁在一個 3 維位置上', '在姿勢空間中內插'],
  record: '● 錄製',
  stopRecording: '■ 停止錄製',
  playBack: '▶ 重播',
  clear: '清除',
  depth: '游標深度 z（拖曳或方向鍵只移動 x、y）',
  recorded: '已錄製',
  pose: '姿勢',
  overshootNote: (theta1, keyHi) =>
    `混合在 A–D 上完全吻合，但在它們之間和之外會超出關鍵姿勢：在標記所圍的範圍內，θ1 達到 ${theta1}°，但沒有任何關鍵姿勢超過 ${keyHi}°。徑向基底函數的混合是一個通過四個關鍵姿勢的平滑函數，而平滑的擬合會甩過它的資料，就像 Lagrange 多項式那樣。`,
  beyondKey: (angle, value, lo, hi) => `${angle} = ${value} 超出所有關鍵姿勢（${lo}° 到 ${hi}°）`,
  overshootHere: (items) => `這裡過衝：${items.join('；')}。`,
  describePose: (at, angles) => `手臂為位於 (${at}) 的游標混合四個關鍵姿勢：關節角度 ${angles}。`,
  cursor: '游標',
  recordedValue: (n, max, recording) => `${max} 個點中的 ${n} 個${recording ? '（錄製中：拖曳游標）' : ''}`,
  describeSpace: (names, at, path) =>
    `3 維空間中的四個標記：A ${names[0]}、B ${names[1]}、C ${names[2]}、D ${names[3]}，各有一個關鍵姿勢；游標位於 (${at})。${path ? `已錄下一條 ${path} 個點的路徑。` : ''}`,
} satisfies Translation<typeof en>;
