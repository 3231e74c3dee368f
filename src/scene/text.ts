import { messages } from '../i18n';

/** The scene's own words: a handle's and a plot's default names, and what a still picture says. */
export default messages('scene/text', {
  handleAt: (label: string, coords: string) => `${label} at (${coords})`,
  plotOf: (y: string, x: string) => `plot of ${y} against ${x}`,
  noWebgl: 'WebGL is off in this browser: a still picture. The controls and formulas still work.',
  webglLost: 'The graphics context was lost: a still picture until it comes back. The controls still work.',
});
