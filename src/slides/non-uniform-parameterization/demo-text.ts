import { messages } from '../../i18n';

/** The words of slide `non-uniform-parameterization`'s demo (English, the source). */
export default messages('slides/non-uniform-parameterization/demo-text', {
  bullets: ['Generally, equally spaced samples in parameter space are not equally spaced along the curve'],
  fraction: 's measured as a fraction of the length L, over the current time step.',
  steps: 'Dots at equal steps Δt',
  question: 'Predict: in which segment does the uniform-u object run fastest? Why?',
  byU: 'Uniform u: u = t',
  byS: 'Uniform arc length: s = L·t',
  plotCaption: 'Speed along the curve per unit of u',
  average: 'average L',
  step: (dt: string, u: number, s: number) =>
    `In this step Δt = ${dt}, uniform u covers ${u} %, uniform s ${s} % of the path`,
  tag: (u: string, percent: number) => `u = ${u}, ${percent} % of the path`,
  describe: (t: string, speed: string, average: string, u: number, s: number) =>
    `At t = ${t}: the uniform-u object is at u = ${t} where the speed |P′(u)| is ${speed} (average ${average}); in this time step it covers ${u} % of the path, the uniform arc-length object ${s} %.`,
  answer: (from: number, length: string, L: string, segments: number) =>
    `Key ${from} to key ${from + 1}, the longest segment (length ${length} of ${L}). Each of the ${segments} segments gets the same Δu = 1/${segments} of parameter whatever its length, so there |P′(u)| is highest.`,
  scrubU: 'uniform-u object: drag along the path to set t',
  scrubS: 'uniform arc-length object: drag along the path to set t',
});
