import { messages } from '../../i18n';

/** What the deck shows of slide `sine-ease` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/sine-ease/text', {
  title: 'Sine Interpolation',
  notes: `Take the piece of the sine between −π/2 and π/2: it rises from −1 to 1, flat at both ends. Shift it up by one and halve it, and map t in [0, 1] onto α in [−π/2, π/2]: that is s(t) = ½ sin(tπ − π/2) + ½.

Scrub the clock and watch the small sine panel: the cursor runs along α while the object runs along the path. Look at the three plots: s is the S-shape, v is a sine hump starting and ending at 0, a is a cosine: largest at the very start and end.

Predict first: with only s(t) drawn, sketch v(t) = ds/dt by dragging the five points on the empty v plot (↑ ↓ on a focused point), then reveal: the real hump is drawn over them with the RMS error of the sketch, as a fraction of the peak π/2. Five straight pieces can come no closer than about 4 %.

Ask: the velocity is continuous, but is the acceleration? (At t = 0 it jumps from 0 to π²/2 ≈ 4.9: the sine ease still has a kick in acceleration.)`,
});
