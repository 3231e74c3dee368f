/**
 * What the deck needs of the scene layer, in one place: the one shared renderer, a slide's stage,
 * the first-draw and frame-work probes, and KaTeX's readiness for print. The deck imports the
 * scene only through this file.
 */
export { sharedRenderer, type SharedRenderer } from './render/renderer';
export { Stage } from './render/stage';
export type { Clock } from './render/clock';
export { firstDrawAt, takeFrameWork } from './render/stats';
export { katexReady, typesetLog } from './formula/formula';
export type { ThemeName } from './theme';
export { StageGroup } from './render/stage-group';
