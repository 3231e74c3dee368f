import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  rigCaption: '骨架：5 個動畫變數',
  spaceCaption: '參數空間（5 個動畫變數中的 3 個）',
  bullets: ['每個關鍵影格是一組參數：高維空間中的一個點', '中間影格就是對這些點做內插'],
  axes: '座標軸：',
  axisAria: (axis) => `${axis} 軸上的動畫變數`,
  pose: '姿勢',
  describeSpace: (axes, t, at) =>
    `參數空間，座標軸為 ${axes.join('、')}。四個關鍵影格是以平滑的 Catmull-Rom 路徑相連的點；在 t = ${t} 時，移動的點位於 ${at.join('、')}。`,
  hiddenAvars: (names) =>
    `${names.join('和')}會移動左邊的手臂，但不會改變這個檢視：${names.length > 1 ? '它們' : '它'}不在立方體的座標軸上（可在「座標軸」中選取）。`,
  avarsOfKey: (n) => `關鍵影格 ${n} 的動畫變數`,
  describeRig: (n) =>
    `一隻有根節點和三個關節的平面手臂，畫在目前的中間影格；正在編輯的關鍵影格 ${n} 是淡色複本，每個關鍵影格的手都是一個有標示的點。綠線是手的路徑。`,
} satisfies Translation<typeof en>;
