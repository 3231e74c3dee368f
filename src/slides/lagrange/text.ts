import { messages } from '../../i18n';

/** What the deck shows of slide `lagrange` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/lagrange/text', {
  title: 'Global Control: Polynomial Interpolation',
  notes: `An n-th degree polynomial fits a curve to n + 1 points. Here the smallest interesting case: a second-degree curve x(u) = au² + bu + c through three points (u1, x1), (u2, x2), (u3, x3).

Each point gives one linear equation in a, b, c: three equations, three unknowns. The matrix rows are [u², u, 1] at each knot; watch its numbers change as you drag a point sideways, and the right-hand side as you drag it up and down. The solution a, b, c is the parabola drawn. Try to push one point onto another's u: the knots stay apart, because two equations for the same u would contradict each other (or repeat).

Ask: drag just one point. Which part of the parabola moves? (All of it: global control. Keep that in mind for the next slide.)`,
});
