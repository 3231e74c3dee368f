import { messages } from '../../i18n';

/** What the deck shows of slide `sine-linear-ease` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/sine-linear-ease/text', {
  title: 'Piecing Curves Together for Ease In/Out',
  notes: `Piece curves together: a quarter of a sine to accelerate until k1, a straight line (constant velocity) from k1 to k2, and a quarter sine to decelerate after k2. Each piece is scaled so the velocity is continuous where they meet.

Drag k1 and k2 on the velocity plot (or focus a knot and use the arrow keys). The pieces alone would cover a distance f, not 1: dividing by f keeps s(1) = 1. Watch f and the cruise velocity 1/f change. Push k1 to 0 or k2 to 1: that ease disappears and the object starts or stops abruptly.

Ask: if the ease-in and ease-out get shorter, must the cruise velocity go up or down? (Down: towards 1, since less time is spent slow. Longer eases mean a faster cruise.)`,
});
