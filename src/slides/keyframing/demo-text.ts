import { messages } from '../../i18n';

/** The words of slide `keyframing`'s demo (English, the source). */
export default messages('slides/keyframing/demo-text', {
  bullets: [
    'The animator specifies the important key frames',
    'The computer generates the in-betweens automatically, using interpolation',
  ],
  inbetweens: 'In-betweens per interval',
  onion: 'Show in-betweens (onion skin)',
  frame: 'Frame',
  caption: 'Five keys and the in-betweens between them',
  clock: 'playhead',
  goToKey: (n: number) => `go to key ${n}`,
  frameKey: (frame: number, frames: number, key: number) =>
    `${frame} of ${frames}: key ${key}, set by the animator`,
  frameInbetween: (frame: number, frames: number) =>
    `${frame} of ${frames}: an in-between, made by the computer`,
  describe: (keys: number, inbetweens: number, onion: boolean) =>
    `${keys} keys joined by a smooth path; ${inbetweens} in-betweens between each pair of keys${onion ? ', all shown as faint copies' : ''}.`,
  key: (n: number) => `key ${n}`,
});
