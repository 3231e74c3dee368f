import { sineLinearEase, type SineLinearEase } from '../math';
import { Formula, num as texNum } from '../scene/formula';
import { Handle } from '../scene/handle';
import { color } from '../scene/theme';
import { clockBar } from './kit/clockbar';
import { slider } from './kit/controls';
import { fmt, orderKnots, PathRunner, quantity, quantityPlot } from './kit/ease-views';
import { readout, row, split } from './kit/layout';
import { num } from './params';
import { defineSlide } from './types';
import './sine-linear-ease.css';

const FORMULA = String.raw`s(t) = \frac{1}{f}\begin{cases}
k_1\frac{2}{\pi}\left(\sin\left(\frac{t}{k_1}\frac{\pi}{2} - \frac{\pi}{2}\right) + 1\right) & t \le k_1 \\
k_1\frac{2}{\pi} + t - k_1 & k_1 \le t \le k_2 \\
k_1\frac{2}{\pi} + k_2 - k_1 + (1 - k_2)\frac{2}{\pi}\sin\left(\frac{t - k_2}{1 - k_2}\frac{\pi}{2}\right) & k_2 \le t
\end{cases}`;

export default defineSlide({
  id: 'sine-linear-ease',
  title: 'Piecing Curves Together for Ease In/Out',
  notes: `Piece curves together: a quarter of a sine to accelerate until k1, a straight line (constant velocity) from k1 to k2, and a quarter sine to decelerate after k2. Each piece is scaled so the velocity is continuous where they meet.

Drag k1 and k2 on the velocity plot (or use the sliders). The pieces alone would cover a distance f, not 1: dividing by f keeps s(1) = 1. Watch f and the cruise velocity 1/f change. Push k1 to 0 or k2 to 1: that ease disappears and the object starts or stops abruptly.

Ask: if the ease-in and ease-out get shorter, must the cruise velocity go up or down? (Down: towards 1, since less time is spent slow. Longer eases mean a faster cruise.)`,
  params: {
    k1: num(0.25, 0, 1, 0.01, 'k1 (end of ease-in)'),
    k2: num(0.7, 0, 1, 0.01, 'k2 (start of ease-out)'),
  },
  mount(ctx) {
    const { main, side } = split(ctx.root, 'wide');
    const c = color('sine');
    const runner = new PathRunner(ctx.stage, main, { caption: 'Spacing chart', runners: [{ color: c }] });
    const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.3 });
    clockBar(main, clock);
    const plots = row(main);
    const vPlot = quantityPlot(ctx.stage, plots, 'v', { y: [0, 1.8], caption: 'v(t): drag k1 and k2', legend: false });
    const sPlot = quantityPlot(ctx.stage, plots, 's', { caption: 's(t)', legend: false });
    let ease: SineLinearEase = sineLinearEase(0.25, 0.7);
    vPlot.fn('v', c, quantity(ease, 'v'));
    sPlot.fn('s', c, quantity(ease, 's'));

    new Formula(side, FORMULA, true, 'ease-formula-small');
    const norm = new Formula(side, '');
    slider(side, ctx, 'k1', { label: 'k1: end of ease-in' });
    slider(side, ctx, 'k2', { label: 'k2: start of ease-out' });
    const cruise = readout(side, 'Cruise');
    const ends = readout(side, 'Normalised');

    let last = { k1: ctx.params.k1, k2: ctx.params.k2 };
    const knotHandle = (key: 'k1' | 'k2'): Handle =>
      new Handle(vPlot.panel, {
        label: key,
        position: [ctx.params[key], 0],
        axis: 0, // time only: the height follows from the normalisation
        min: [0, 0],
        max: [1, 2],
        step: 0.01,
        color: c,
        // Stop at the other knot: k1 never passes k2.
        constrain: (p) => [key === 'k1' ? Math.min(p[0]!, ctx.params.k2) : Math.max(p[0]!, ctx.params.k1), p[1]!],
        describe: (p) => `${key} at t = ${fmt(p[0]!)}`,
        onMove: (p, phase) => ctx.set({ [key]: Math.round(p[0]! * 100) / 100 }, { commit: phase === 'end' }),
      });
    const handles = { k1: knotHandle('k1'), k2: knotHandle('k2') };

    const draw = (t: number): void => {
      runner.draw(t);
      vPlot.cursor(t);
      sPlot.cursor(t);
    };
    const update = (): void => {
      const p = ctx.params;
      const [k1, k2] = orderKnots(p.k1, p.k2, p.k1 !== last.k1 ? 'first' : 'second');
      if (k1 !== p.k1 || k2 !== p.k2) {
        ctx.set({ k1, k2 }); // listeners run again with ordered knots
        return;
      }
      last = { k1: p.k1, k2: p.k2 };
      ease = sineLinearEase(p.k1, p.k2);
      vPlot.setFn('v', quantity(ease, 'v'));
      sPlot.setFn('s', quantity(ease, 's'));
      handles.k1.set([p.k1, 1 / ease.f]);
      handles.k2.set([p.k2, 1 / ease.f]);
      norm.set(
        String.raw`f = k_1\tfrac{2}{\pi} + k_2 - k_1 + (1 - k_2)\tfrac{2}{\pi} = ${texNum(ease.f, 3)}`,
      );
      cruise.set(`v = 1/f = ${fmt(ease.peakVelocity, 3)}, peak |a| = ${fmt(ease.peakAcceleration)}`);
      ends.set(`s(1) = ${fmt(ease.distance(1), 3)}, v(0) = ${fmt(ease.velocity(0), 3)}, v(1) = ${fmt(ease.velocity(1), 3)}`);
      runner.setProfile(0, ease, 16);
      const eases = [p.k1 > 0 ? `eases in until t = ${fmt(p.k1)}` : 'starts abruptly (k1 = 0)', p.k2 < 1 ? `eases out from t = ${fmt(p.k2)}` : 'stops abruptly (k2 = 1)'];
      runner.panel.describe(
        `Sine ease-in, constant velocity, sine ease-out: the object ${eases[0]}, cruises at ${fmt(1 / ease.f, 3)} between, and ${eases[1]}. ` +
          `The pieces cover f = ${fmt(ease.f, 3)}; dividing by f makes s(1) = 1.`,
      );
      draw(clock.t);
    };
    clock.onTick(draw);
    ctx.onParams(update);
    update();
    return { dispose: () => Object.values(handles).forEach((h) => h.dispose()) };
  },
});
