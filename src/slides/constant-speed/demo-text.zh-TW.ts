import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  caption: '等時間間隔的記號間距相等',
  bullets: ['如果單位是公尺和秒，就是以 1 m/s 移動', '太簡單了，不是我們想要的'],
  frames: '影格數（等時間間隔）',
  units: '單位',
  stepPerFrame: '每格前進',
  jumpAt0: 't = 0 時的速度跳動',
  question: '真實的物體在 t = 0 時會感覺到什麼？',
  prediction: '你的預測',
  guesses: { nothing: '什麼都沒有：速度是固定的', jolt: '一次衝擊' },
  right: '正確：',
  no: '不對：',
  answer: 'v 瞬間從 0 跳到 1：無限大的加速度，開始時一次衝擊，停下時又一次。這就是課程說它太過簡單的原因。',
  unitsValue: (L) => `v = 每單位 t 走 1 條路徑；s 以 m、t 以 s 計時為 1 m/s：這條 ${L} m 的路徑要走 ${L} s`,
  stepValue: (n, ds, m) => `每格 Δs = 1/${n} = 路徑的 ${ds}（${m} m）`,
  jumpValue: (v) => `0 → ${v} 瞬間完成：突然起動、突然停下`,
  describe: (L, n, m) =>
    `沿 ${L} m 的路徑等速前進：${n} 個影格，每格都移動同樣的 ${m} m。速度在 t = 0 從 0 跳到 1，在 t = 1 又跳回 0，所以物體突然起動、突然停下。`,
} satisfies Translation<typeof en>;
