import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  bullets: ['動畫師指定重要的關鍵影格', '電腦以內插自動產生中間影格'],
  inbetweens: '每個間隔的中間影格數',
  onion: '顯示中間影格（洋蔥皮）',
  frame: '影格',
  caption: '五個關鍵影格，以及它們之間的中間影格',
  clock: '播放頭',
  goToKey: (n) => `跳到關鍵影格 ${n}`,
  frameKey: (frame, frames, key) => `第 ${frame} 格，共 ${frames} 格：關鍵影格 ${key}，由動畫師設定`,
  frameInbetween: (frame, frames) => `第 ${frame} 格，共 ${frames} 格：中間影格，由電腦產生`,
  describe: (keys, inbetweens, onion) =>
    `${keys} 個關鍵影格以平滑路徑相連；每兩個關鍵影格之間有 ${inbetweens} 個中間影格${onion ? '，全部以淡色複本顯示' : ''}。`,
  key: (n) => `關鍵影格 ${n}`,
} satisfies Translation<typeof en>;
