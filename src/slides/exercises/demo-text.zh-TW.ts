import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  notTried: '尚未嘗試',
  solved: (tries) => `已解出（${tries} 次嘗試）`,
  shown: (tries) => `已顯示解答（${tries} 次嘗試）`,
  notSolved: (tries) => `尚未解出（${tries} 次嘗試）`,
  intro: '每個練習都會自己批改：設定投影片，按「檢查」，看看理由。答錯一次之後會出現提示。',
  show: '顯示',
  shows: { all: '全部', open: '尚未解出', solved: '已解出' },
  exercise: '練習',
  exerciseValue: (i, title) => `${i}. ${title}`,
  caption: '沿著課程排列的練習',
  noneSolved: '還沒有解出任何練習。',
  allSolved: '全部解出了。',
  hintFor: (title, hint) => `「${title}」的提示：${hint}`,
  summary: (solved, total) => `這次瀏覽中已解出 ${total} 個練習中的 ${solved} 個。`,
  describe: (total, solved, at) =>
    `一列 ${total} 個點，依課程順序每個練習一個；${solved} 個實心（已解出）；練習 ${at} 被圈起來。`,
} satisfies Translation<typeof en>;
