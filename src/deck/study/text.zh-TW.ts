import type { Translation } from '../../i18n';
import type en from './text';

export default {
  switchToSlides: '切換到投影片',
  skip: '跳到講義內容',
  intro:
    '整份講義放在一頁：每張投影片都附上即時示範和講者的備忘稿。邊讀邊拖曳、播放、改動示範；每個課堂提問的答案都先藏起來，等你想看時再打開。',
  contents: '目錄',
  slideCount: (n) => `${n} 張投影片`,
  lectureLabel: (title) => `${title}：講義`,
  slide: '投影片 ',
  backToContents: '回到目錄',
  question: '想一想',
  showAnswer: '顯示答案',
  hideAnswer: '隱藏答案',
  instead: '改為從頭顯示整份講義。',
} satisfies Translation<typeof en>;
