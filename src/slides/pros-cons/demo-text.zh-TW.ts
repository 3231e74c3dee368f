import type { Translation } from '../../i18n';
import type en from './demo-text';

export default {
  bullets: [
    '能好好控制動作',
    '省去了傳統動畫的大部分勞力，但仍然非常耗費人力',
    '不適用於複雜的場景：水、煙、風中的草、群眾',
  ],
  caption: '每個物體都以手動設定關鍵影格',
  scene: '場景',
  sceneLabels: { grass: '風中的草', crowd: '群眾' },
  objects: '物體數',
  shotLength: '鏡頭長度',
  seconds: (s) => `${s} 秒`,
  keysByHand: '個關鍵影格要手動設定',
  tex: { blades: '草葉', people: '人', avars: '動畫變數', keysPerAvar: '每個動畫變數的關鍵影格' },
  describe: (grass, objects, avars, seconds, perAvar, total) =>
    `${objects} ${grass ? '片草葉在風中搖曳' : '個人在四處走動'}。每個有 ${avars} 個動畫變數，在 ${seconds} 秒內每 4 格一個關鍵影格（每個動畫變數 ${perAvar} 個關鍵影格），動畫師要手動設定 ${total} 個關鍵影格。`,
} satisfies Translation<typeof en>;
