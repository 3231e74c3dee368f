/**
 * What the deck needs of the scene layer, in one place: the one shared renderer, a slide's stage,
 * the first-draw and frame-work probes, and KaTeX's readiness for print. The deck imports the
 * scene only through this file.
 */
export { sharedRenderer, type SharedRenderer } from './renderer';
export { Stage } from './stage';
export type { Clock } from './clock';
export { firstDrawAt, takeFrameWork } from './stats';
export { katexReady, typesetLog } from './formula';
export type { ThemeName } from './theme';
export { StageGroup } from './stage-group';
