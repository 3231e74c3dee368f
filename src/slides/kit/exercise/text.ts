import { messages } from '../../../i18n';

/** Every exercise's title, task and hint, by its permanent id (English, the source). */
export default messages('slides/kit/exercise/text', {
  'continuity-c2': {
    title: 'From C1 to C2',
    task: 'Move b0, b1, b2 of the second cubic so its joint with the first is C2: P, P′ and P″ each jump by less than 0.1 % of their size.',
    hint: 'C2 asks P″ to match: b2 − 2b1 + b0 = p2 − 2p3 + p4, with p1 … p4 the first cubic’s controls. With b0 on the joint and b1 mirroring p3 through it (C1), that puts b2 at p2 + 4(p4 − p3); the handles snap there.',
  },
  'lagrange-line': {
    title: 'A parabola that is a line',
    task: 'Drag the points until the parabola through them is a straight line: |a| ≤ 0.02.',
    hint: 'The u² term vanishes when the middle point lies on the line through the outer two.',
  },
  'lagrange-degree': {
    title: 'When the wiggle takes over',
    task: 'Find the lowest degree n at which the Lagrange polynomial’s largest error exceeds 1.5 (one and a half times the height of the bell).',
    hint: 'Reveal the Lagrange curve and read its error in the caption as you raise n: even and odd degrees behave differently.',
  },
  'hermite-through': {
    title: 'Through the target',
    task: 'Choose the tangents P′(0), P′(1) so the curve passes within 0.05 of the ring at (0.5, −0.6).',
    hint: 'P(½) = (p1 + p2)/2 + (P′(0) − P′(1))/8: the difference of the tangents moves the middle of the curve.',
  },
  'bezier-peak': {
    title: 'The top of the arch',
    task: 'Set u to the curve’s highest point: P(u) no more than 0.002 below the top.',
    hint: 'At the top the tangent is horizontal: the y component of P′(u) changes sign there.',
  },
  'bezier-g1': {
    title: 'Smooth, but not C1',
    task: 'With the handles free, make the joint p4 G1 but not C1: tangents within 1° of one direction, speed ratio right/left below 0.8 or above 1.25.',
    hint: 'Keep p3, p4 and p5 on one line, and make one leg clearly longer than the other: G1 asks only for the same direction.',
  },
  'catmull-rom-band': {
    title: 'Tension inside a band',
    task: 'Find the largest tension s (in steps of 0.05) at which the curve stays within 0.07 of the polygon p1 … p6.',
    hint: 's = 0 runs along the chords; the curve bulges more as s grows. Step s up until it leaves the band.',
  },
  'segment-length': {
    title: 'An arc 1.5 long',
    task: 'Find the arc length, and set u₁ and u₂ so that arclength(u₁, u₂) = 1.5 to within 0.05.',
    hint: 'Equal steps of u are not equal lengths: near the long segment a small step of u covers a lot of arc.',
  },
  'table-samples': {
    title: 'Enough samples',
    task: 'Choose the fewest samples N on the slider for which the table’s length is off by less than 0.1 %.',
    hint: 'The error falls about four times when N doubles (slope −2 on the plot).',
  },
  'lookup-half': {
    title: 'Halfway, by hand',
    task: 'From the table shown, find the u at which s reaches half the table’s length, interpolating linearly between rows; type it to within 0.005.',
    hint: 'Halve the last row’s s, find the two rows around it, and go the same fraction of the way from their u₁ to u₂.',
  },
  'peak-velocity': {
    title: 'A lower peak velocity',
    task: 'Set k1 and k2 so the peak velocity is at most 1.1, with the ease-in and the ease-out each at least 0.1 long.',
    hint: 'The peak is the cruise speed 1/f: the longer the straight part, the larger f and the lower the peak.',
  },
  'decel-twice': {
    title: 'A quick stop',
    task: 'Set t1 and t2 so the deceleration D is twice the acceleration A (D/A within 0.02 of 2).',
    hint: 'A·t1 = D·(1 − t2) = v0, so D/A = t1/(1 − t2).',
  },
  'ease-order': {
    title: 'Gentlest first',
    task: 'Order sine, sine + linear (k1 = 0.25, k2 = 0.75) and the parabolic ease set here by their peak |acceleration|, gentlest first.',
    hint: 'Sine peaks at π²/2 at the start; the sine + linear ease packs its speed-up into the first quarter; the parabolic at A = v0/t1.',
  },
});
