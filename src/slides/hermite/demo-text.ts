import { messages } from '../../i18n';

/** The words of slide `hermite`'s demo (English, the source). */
export default messages('slides/hermite/demo-text', {
  caption: (tangentNote: string) => `Hermite curve; ${tangentNote}: P′(0)/3, P′(1)/3`,
  component: 'Component',
  solution: 'Solution:',
  describe: (p1: string, p2: string, t1: string, t2: string) =>
    `A cubic Hermite curve from p1 ${p1} to p2 ${p2}, leaving along P′(0) = ${t1} and arriving along P′(1) = ${t2}.`,
});
