import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  kicker: '電腦動畫',
  heading: '關鍵影格內插',
  author: '林文杰（Wen-Chieh Lin），國立交通大學',
  source: { before: '取材自 Parent《', title: 'Computer Animation', after: '》第 3 章與附錄 B' },
  hintDrag: '拖曳一個關鍵影格。',
  hintKeysEmbed: '按 K 播放或暫停。',
  hintKeys: '按 K 播放或暫停，按 → 到下一張投影片。',
  hintReflow: '按畫面底部的「下一張 ›」繼續。',
  hintStudy: '往下捲動繼續閱讀。',
  caption: (frames, inbetweens, perGap) =>
    `關鍵影格在第 ${frames.join('、')} 格；${inbetweens} 個中間影格，每個間隔 ${perGap} 個`,
  describe: (inbetweens) =>
    `一個角色沿著平滑的路徑通過五個關鍵影格，分別在第 0、5、10、15、20 格；${inbetweens} 個淡色複本是中間影格，每個間隔四個，關鍵影格越近，它們就越密。`,
  key: (n) => `關鍵影格 ${n}`,
} satisfies Translation<typeof en>;
