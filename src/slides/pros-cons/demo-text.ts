import { messages } from '../../i18n';

/** The words of slide `pros-cons`'s demo (English, the source). */
export default messages('slides/pros-cons/demo-text', {
  bullets: [
    'Good control over motion',
    'Eliminates much of the labour of traditional animation, but still very labour-intensive',
    'Impractical for complex scenes: water, smoke, grass in the wind, crowds',
  ],
  caption: 'Every object keyed by hand',
  scene: 'Scene',
  sceneLabels: { grass: 'grass in the wind', crowd: 'a crowd' },
  objects: 'Objects',
  shotLength: 'Shot length',
  seconds: (s: number) => `${s} s`,
  keysByHand: 'keys to set by hand',
  /** Words under the formula's braces (TeX text). */
  tex: { blades: 'blades', people: 'people', avars: 'avars', keysPerAvar: 'keys per avar' },
  describe: (
    grass: boolean,
    objects: number,
    avars: number,
    seconds: number,
    perAvar: number,
    total: string,
  ) =>
    `${objects} ${grass ? 'blades swaying in the wind' : 'people walking about'}. With ${avars} avars each and a key every 4 frames for ${seconds} s (${perAvar} keys per avar), an animator would set ${total} keys by hand.`,
});
